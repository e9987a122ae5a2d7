#pragma once
// A scenario as an OMPL control problem. Internal to strategies/ompl (includes OMPL headers).

#include <cstdint>
#include <memory>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/SpaceInformation.h>

#include "framework/planning/planner_statistics.h"
#include "framework/scenario/scenario.h"

namespace bboe::ompl_adapter {

// What the adapters count while OMPL plans; OMPL itself counts none of it.
struct OmplCounters {
  std::uint64_t control_samples = 0;  // each sampled control is propagated once
  std::uint64_t integration_steps = 0;
  std::uint64_t validity_checks = 0;
  PhaseTimes phases;
};

struct OmplProblem {
  ompl::control::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  std::shared_ptr<OmplCounters> counters;
};

// The scenario's spaces (ompl_space.h); a propagator applying System::step once per OMPL
// propagation step (step size = dt, control durations = the system's edge step range); a
// validity checker calling our StateValidityChecker on every step's state; the start; and a
// goal region around the goal's (x, y) decided by GoalRegion::contains. The scenario must
// outlive the problem.
OmplProblem makeOmplProblem(const Scenario& scenario);

}  // namespace bboe::ompl_adapter
