#pragma once
// Monte-Carlo propagation (GBRRT, RRT): sample K random controls and durations within bounds,
// integrate each from the node, keep the valid one that ends closest to the target. Reverse
// trees integrate backward in time, so their motions end at the node.

#include <memory>

#include "strategies/extender.h"

namespace bboe {

struct MonteCarloOptions {
  int propagations = 10;  // K: the paper's "multiple propagations"
};

std::unique_ptr<ExtenderFactory> makeMonteCarloExtenderFactory();

}  // namespace bboe
