#pragma once
// "<planner>+connect": the planner run toward a relaxed goal, then the goal-connection step
// (goal_connection.h) to the scenario's own goal. A miss starts a fresh round under the same
// budget. Goals without a whole-state ball have nothing to relax: the inner planner runs alone.

#include <memory>
#include <string>

#include "framework/planning/planner.h"

namespace bboe {

std::unique_ptr<Planner> makeGoalConnected(std::string name, std::unique_ptr<Planner> inner);

}  // namespace bboe
