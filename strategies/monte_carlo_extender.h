#pragma once
// Monte-Carlo propagation (GBRRT, RRT): sample K random controls and durations within bounds
// (or from the system's action set), integrate each from the node, keep the valid one that
// ends closest to the target. Reverse trees integrate backward in time, so their motions end
// at the node.
//
// The bundle-drawn variant (the official implementation's "-EB" planners) takes each of the K
// (control, duration) pairs from a uniformly random near edge of the bundle instead: an edge
// whose start (forward) or end (reverse) non-pose state lies within theta of the node's. The
// motion is still integrated from the node, not placed, so it is exact whatever the node's
// non-pose state.

#include <memory>

#include "strategies/extender.h"

namespace bboe {

struct MonteCarloOptions {
  int propagations = 10;  // K: the paper's "multiple propagations"
  double theta = 0.1;     // the bundle-drawn variant's near radius over the non-pose components
};

enum class ControlSource { kSampled, kBundle };

std::unique_ptr<ExtenderFactory> makeMonteCarloExtenderFactory(ControlSource source = ControlSource::kSampled);

}  // namespace bboe
