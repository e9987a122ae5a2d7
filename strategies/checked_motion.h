#pragma once
// A constant-control motion integrated step by step and checked after every step: the
// Monte-Carlo propagation of the baselines and rrt_star's replay of a branch share it.

#include <optional>

#include "framework/planning/planner_statistics.h"
#include "framework/world/state_validity_checker.h"
#include "strategies/expansion.h"

namespace bboe {

// Integrates u from x for `steps` RK4 steps of length h (negative: backward in time), timing
// integration and checks into `stats`. Returns the end state and the (x, y) length, or nullopt
// at the first invalid step or sweep. x itself is not checked: it is already a tree node.
std::optional<Expansion> integrateChecked(const StateValidityChecker& checker, ValidityWorkspace& ws, const State& x,
                                          const Control& u, int steps, double h, PlannerStatistics& stats);

}  // namespace bboe
