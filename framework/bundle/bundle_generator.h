#pragma once
// Offline generation of a bundle of edges (paper Sec. IV): each edge starts at pose 0 with
// its other state components sampled within bounds, applies a control sampled within bounds
// for a sampled whole number of steps, integrated with System::step. Edges whose own motion
// leaves the state bounds are resampled. Runs in parallel with TBB; the result depends only
// on (system, options), never on the thread count.
//
// A control grid (a maneuver library, as GBRRT's 190-edge one) replaces the sampled control:
// edge i applies the (i mod G)-th of the G grid combinations (action_grid.h), so every
// combination appears and a bundle of G edges is the library itself. A grid that does not fit
// the system's controls is refused (InputError on "--control-grid").

#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/bundle/bundle_columns.h"
#include "framework/bundle/edge_bundle.h"
#include "systems/system.h"

namespace bboe {

struct BundleGenerationOptions {
  std::size_t edges = 10000;
  std::uint64_t seed = 1;
  // Empty: controls sampled within bounds. Otherwise one list of values per control component.
  ActionGrid control_grid;
  // Edge durations in whole steps, [min, max]; {0, 0}: the model's edge_duration_steps. (The
  // official 1 000-edge library: its 190 actions for 0.1 to 1.0 s.)
  int min_steps = 0;
  int max_steps = 0;
  // Per non-pose state component, the share of edge starts placed exactly at one of its bounds
  // (SystemDescription::bundle_extreme_fractions); empty: every start uniform.
  std::vector<double> extreme_fractions;
};

BundleColumns generateBundleColumns(const System& system, const BundleGenerationOptions& options);
EdgeBundle generateBundle(const System& system, const BundleGenerationOptions& options);

}  // namespace bboe
