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
  // K in the bidirectional search's random step (Alg. 1 line 28); 0: `propagations`. The official
  // GBRRT tries one there (gbrrt.py plan_path, num_trials=1).
  int random_propagations = 0;
  double theta = 0.1;     // the bundle-drawn variant's near radius over the non-pose components
  // The bundle-drawn variant: 0 draws near edges with replacement. n > 0 keeps, per tree node,
  // its first n near edges (ascending) and draws only those not yet tried from that node, as
  // the official -EB planners do (gbrrt.py max_num_edges_per_node, 3000).
  int untried_edges = 0;
};

enum class ControlSource { kSampled, kBundle };

std::unique_ptr<ExtenderFactory> makeMonteCarloExtenderFactory(ControlSource source = ControlSource::kSampled);

}  // namespace bboe
