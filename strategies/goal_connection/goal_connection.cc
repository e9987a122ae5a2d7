#include "strategies/goal_connection/goal_connection.h"

#include <utility>

#include "framework/steering/optimized_steer.h"
#include "framework/world/state_validity_checker.h"

namespace bboe {

std::optional<std::vector<Control>> connectToGoal(const Scenario& scenario, const State& from,
                                                  const GoalConnectionOptions& options) {
  const System& system = *scenario.system;
  const OptimizedSteer steer =
      optimizeSteer(system, from, scenario.goal.goal, {options.steps, options.max_iterations, options.max_seconds});
  // The optimum is only a proposal: re-integrated and its sweeps checked step by step here, and the whole
  // solution is validated again by its caller's user.
  const StateValidityChecker checker(system, scenario.world);
  ValidityWorkspace workspace;
  std::vector<Control> controls;
  State x = from;
  for (const Control& u : steer.controls) {
    State next = system.step(x, u);
    controls.push_back(u);
    if (!checker.isValidStep(x, u, next, workspace)) return std::nullopt;
    x = std::move(next);
    if (scenario.goal.contains(x)) return controls;
  }
  return std::nullopt;
}

}  // namespace bboe
