#pragma once
// The last steering step to a tight goal. Bundle and Monte-Carlo trees land near a goal, rarely
// within dynobench's distance < 3e-2 of it; a short trajectory optimisation (Ceres) from a state
// near the goal closes that gap, and its result is re-integrated and re-checked before use.

#include <optional>
#include <vector>

#include "framework/core/types.h"
#include "framework/scenario/scenario.h"

namespace bboe {

struct GoalConnectionOptions {
  int steps = 30;            // controls to optimise, each held for one dt
  int max_iterations = 100;  // Ceres iterations per attempt
  double max_seconds = 1e9;  // Ceres's own time limit (the caller's remaining budget)
};

// Per-step controls that drive `from` into scenario.goal with every state valid, ending at the
// first state inside the goal; nullopt when the optimum misses the goal or collides.
std::optional<std::vector<Control>> connectToGoal(const Scenario& scenario, const State& from,
                                                  const GoalConnectionOptions& options);

}  // namespace bboe
