// The five OMPL control planners, configured as an OMPL user would: OMPL's defaults, exposed
// as declared parameters.
#include <limits>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>

#include "strategies/ompl/ompl_planner.h"
#include "strategies/ompl/ompl_planners.h"

namespace bboe {
namespace {
namespace ob = ompl::base;
namespace oc = ompl::control;
using ompl_adapter::OmplPlanner;

// Radii and ranges are in the state space's distance (metres for the weighted (x, y) part).
constexpr double kMaxRadius = 100.0;
constexpr const char* kGoalBiasDoc = "probability of steering towards a sampled goal state";

class OmplRrt final : public OmplPlanner {
 public:
  OmplRrt() : OmplPlanner("ompl.rrt") {
    params_.declare("goal_bias", &goal_bias_, 0.0, 1.0, kGoalBiasDoc);
    params_.declare("intermediate_states", &intermediate_states_, "add every step's state to the tree");
  }

 private:
  ob::PlannerPtr makePlanner(const oc::SpaceInformationPtr& si) const override {
    auto planner = std::make_shared<oc::RRT>(si);
    planner->setGoalBias(goal_bias_);
    planner->setIntermediateStates(intermediate_states_);
    return planner;
  }
  double goal_bias_ = 0.05;
  bool intermediate_states_ = false;
};

class OmplSst final : public OmplPlanner {
 public:
  OmplSst() : OmplPlanner("ompl.sst") {
    params_.declare("goal_bias", &goal_bias_, 0.0, 1.0, kGoalBiasDoc);
    params_.declare("selection_radius", &selection_radius_, 0.0, kMaxRadius,
                    "radius within which the lowest-cost node is selected for extension");
    params_.declare("pruning_radius", &pruning_radius_, 0.0, kMaxRadius,
                    "radius of the witnesses within which only the cheapest node survives");
  }

 private:
  ob::PlannerPtr makePlanner(const oc::SpaceInformationPtr& si) const override {
    auto planner = std::make_shared<oc::SST>(si);
    planner->setGoalBias(goal_bias_);
    planner->setSelectionRadius(selection_radius_);
    planner->setPruningRadius(pruning_radius_);
    return planner;
  }
  // Path length with an infinite cost threshold: any exact solution satisfies it, so SST
  // stops at its first one like the other planners.
  void configureProblem(ob::ProblemDefinition& pdef) const override {
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(pdef.getSpaceInformation());
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    pdef.setOptimizationObjective(objective);
  }
  double goal_bias_ = 0.05;
  double selection_radius_ = 0.2;
  double pruning_radius_ = 0.1;
};

class OmplKpiece1 final : public OmplPlanner {
 public:
  OmplKpiece1() : OmplPlanner("ompl.kpiece1") {
    params_.declare("goal_bias", &goal_bias_, 0.0, 1.0, "probability of expanding from the best-scored cells");
    params_.declare("border_fraction", &border_fraction_, 0.0, 1.0, "fraction of expansions from border cells");
    params_.declare("good_score_factor", &good_score_factor_, 0.01, 1.0, "score factor of a cell after progress");
    params_.declare("bad_score_factor", &bad_score_factor_, 0.01, 1.0, "score factor of a cell after no progress");
    params_.declare("max_close_samples", &max_close_samples_, 1, 1000,
                    "states kept as close to the goal for goal-biased expansion");
  }

 private:
  ob::PlannerPtr makePlanner(const oc::SpaceInformationPtr& si) const override {
    auto planner = std::make_shared<oc::KPIECE1>(si);
    planner->setGoalBias(goal_bias_);
    planner->setBorderFraction(border_fraction_);
    planner->setCellScoreFactor(good_score_factor_, bad_score_factor_);
    planner->setMaxCloseSamplesCount(max_close_samples_);
    return planner;
  }
  double goal_bias_ = 0.05;
  double border_fraction_ = 0.8;
  double good_score_factor_ = 0.9;
  double bad_score_factor_ = 0.45;
  int max_close_samples_ = 30;
};

class OmplPdst final : public OmplPlanner {
 public:
  OmplPdst() : OmplPlanner("ompl.pdst") { params_.declare("goal_bias", &goal_bias_, 0.0, 1.0, kGoalBiasDoc); }

 private:
  ob::PlannerPtr makePlanner(const oc::SpaceInformationPtr& si) const override {
    auto planner = std::make_shared<oc::PDST>(si);
    planner->setGoalBias(goal_bias_);
    return planner;
  }
  double goal_bias_ = 0.05;
};

class OmplEst final : public OmplPlanner {
 public:
  OmplEst() : OmplPlanner("ompl.est") {
    params_.declare("goal_bias", &goal_bias_, 0.0, 1.0, kGoalBiasDoc);
    params_.declare("range", &range_, 0.0, kMaxRadius,
                    "radius of the neighbourhood sampled around a chosen state; 0: OMPL's default (0.2 x the "
                    "space's maximum extent)");
  }

 private:
  ob::PlannerPtr makePlanner(const oc::SpaceInformationPtr& si) const override {
    auto planner = std::make_shared<oc::EST>(si);
    planner->setGoalBias(goal_bias_);
    planner->setRange(range_);
    return planner;
  }
  double goal_bias_ = 0.05;
  double range_ = 0.0;
};

template <typename P>
PlannerEntry entry(std::string name, std::string summary) {
  return {std::move(name), std::move(summary), [] { return std::make_unique<P>(); }};
}

}  // namespace

void registerOmplPlanners(PlannerRegistry& r) {
  r.add(entry<OmplRrt>("ompl.rrt", "OMPL's control RRT (goal-biased, random controls)"));
  r.add(entry<OmplSst>("ompl.sst", "OMPL's SST, stopping at its first solution (path-length objective)"));
  r.add(entry<OmplKpiece1>("ompl.kpiece1", "OMPL's control KPIECE1 on an (x, y) grid projection"));
  r.add(entry<OmplPdst>("ompl.pdst", "OMPL's PDST on an (x, y) projection"));
  r.add(entry<OmplEst>("ompl.est", "OMPL's control EST on an (x, y) grid projection"));
}

}  // namespace bboe
