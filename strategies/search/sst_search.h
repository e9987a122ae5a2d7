#pragma once
// SST (Li, Littlefield & Bekris 2016) as the official BBoE benchmark runs it: first solution.

#include <memory>
#include <string>

#include "framework/planning/planner.h"
#include "strategies/extender.h"

namespace bboe {

// A forward tree that extends the cheapest active node near each sample and keeps, per
// witness ball, only its cheapest node active; `extender` grows it (Monte-Carlo propagation
// for sst, bundle-drawn controls for sst_eb).
std::unique_ptr<Planner> makeSstSearch(std::string name, std::unique_ptr<ExtenderFactory> extender);

}  // namespace bboe
