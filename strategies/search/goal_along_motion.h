#pragma once
// The official BBoE code's goal test along a motion (gbrrt.py extend_tree_for, bboe.py
// _add_forward_node): a forward motion that ends outside the goal but within `within` of it has
// its steps tested one by one, and it is cut at the first step inside the goal.

#include "framework/planning/param_set.h"
#include "framework/scenario/goal_region.h"
#include "strategies/expansion.h"
#include "systems/system.h"

namespace bboe {

void declareGoalStepsWithin(ParamSet& params, double* within);

// `motion` starts at `from` (a forward tree node). True when it ends in the goal, after being
// cut at its first step in the goal when `within` > 0 allows that. A cut motion is integrated
// from `from` with the system's step, as the validator re-integrates it.
bool reachesGoalAlong(const System& system, const GoalRegion& goal, double within, const State& from, Expansion& motion);

}  // namespace bboe
