#pragma once
// The process's registries, each holding the built-ins from its first use on: planners,
// edge-selection strategies, tree directionalities and systems. A program or a plug-in extends
// them with add() before it plans (framework/core/named_registry.h says why not during).

#include "framework/planning/planner_registry.h"
#include "strategies/search/tree_search.h"
#include "strategies/selection/edge_selection.h"
#include "systems/system_registry.h"

namespace bboe {

// Every built-in planner (strategies/register_builtins.cc).
void registerBuiltinPlanners(PlannerRegistry& registry);
PlannerRegistry& plannerRegistry();

}  // namespace bboe
