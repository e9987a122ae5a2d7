#pragma once
// Kinodynamic RRT* without a steering function (issue 5); the design is in rrt_star_search.cc.

#include <memory>
#include <string>

#include "framework/planning/planner.h"
#include "strategies/extender.h"

namespace bboe {

// An asymptotically improving forward tree whose connections are extensions that end within
// a tolerance of their target; `extender` grows it (Monte-Carlo propagation for rrt_star).
std::unique_ptr<Planner> makeRrtStarSearch(std::string name, std::unique_ptr<ExtenderFactory> extender);

}  // namespace bboe
