#pragma once
// The facade around one ompl::control planner. Internal to strategies/ompl (includes OMPL
// headers); the planners themselves are registered by registerOmplPlanners (ompl_planners.h).

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/SpaceInformation.h>
#include <string>

#include "framework/planning/planner.h"

namespace bboe::ompl_adapter {

// Seeds OMPL (ompl_seed.h), builds the OMPL problem for the scenario, runs the planner until
// the termination (its iteration budget counts sampled controls) and converts an exact
// solution; an approximate one is reported as unsolved.
class OmplPlanner : public Planner {
 public:
  explicit OmplPlanner(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  PlanResult solve(const PlanningProblem& problem, const Termination& termination) final;

 protected:
  // The configured planner; the parameters are this object's declared fields.
  virtual ompl::base::PlannerPtr makePlanner(const ompl::control::SpaceInformationPtr& si) const = 0;
  // For planners that need more than start and goal, e.g. an optimization objective.
  virtual void configureProblem(ompl::base::ProblemDefinition& /*pdef*/) const {}

 private:
  std::string name_;
};

}  // namespace bboe::ompl_adapter
