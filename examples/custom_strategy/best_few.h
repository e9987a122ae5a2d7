#pragma once
// An example plug-in: an edge-selection strategy ("best_few": the `width` best-ranked near
// edges), an extender that falls back to Monte-Carlo propagation when the bundle gives nothing,
// and a planner ("bboe_best_few") that combines them on BBoE's bidirectional search.

namespace best_few {

// Adds the strategy and the planner to the program's registries; call once, before planning.
void registerBestFew();

}  // namespace best_few
