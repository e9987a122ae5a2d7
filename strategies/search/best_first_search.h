#pragma once
// BoE as the official BBoE benchmark runs it (src/BoE.py): best-first over every motion.

#include <memory>
#include <string>

#include "framework/planning/planner.h"
#include "strategies/extender.h"

namespace bboe {

// A forward tree grown best-first on f = g + h (h the straight (x, y) distance to the goal)
// by full expansions; `extender` must expand fully (the bundle extender does).
std::unique_ptr<Planner> makeBestFirstSearch(std::string name, std::unique_ptr<ExtenderFactory> extender);

}  // namespace bboe
