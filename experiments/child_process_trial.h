#pragma once
// OMPL draws the seeds of its random generators once per process, in object-creation order,
// which TBB's threads make nondeterministic (strategies/ompl/ompl_seed.h). A sweep therefore
// runs every OMPL trial in a `bboe plan` child process of its own, seeded with the trial's seed
// before any OMPL object exists: the trial is then reproducible whatever the thread count.

#include <string>

#include "experiments/manifest.h"
#include "experiments/trial_plan.h"
#include "framework/planning/planner.h"
#include "framework/scenario/scenario.h"

namespace bboe {

bool plannerNeedsOwnProcess(const std::string& planner);

// Runs `bboe plan` on the scenario (written to a temporary YAML file) and reads its solution
// back. Throws InputError when the child fails with bad input or writes no solution.
PlanResult planInChildProcess(const Scenario& scenario, const PlannerConfig& config, const TrialSpec& spec,
                              const Manifest& manifest);

}  // namespace bboe
