#pragma once
// Offline generation of a bundle of edges (paper Sec. IV): each edge starts at pose 0 with
// its other state components sampled within bounds, applies a control sampled within bounds
// for a sampled whole number of steps, integrated with System::step. Edges whose own motion
// leaves the state bounds are resampled. Runs in parallel with TBB; the result depends only
// on (system, edge count, seed), never on the thread count.

#include <cstddef>
#include <cstdint>

#include "framework/bundle/bundle_columns.h"
#include "framework/bundle/edge_bundle.h"
#include "systems/system.h"

namespace bboe {

struct BundleGenerationOptions {
  std::size_t edges = 10000;
  std::uint64_t seed = 1;
};

BundleColumns generateBundleColumns(const System& system, const BundleGenerationOptions& options);
EdgeBundle generateBundle(const System& system, const BundleGenerationOptions& options);

}  // namespace bboe
