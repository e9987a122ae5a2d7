#pragma once
// The default bundle of a system, used when no --bundle is given: 10 000 edges (or the model's
// bundle_edges, or its action set) from a fixed
// seed, generated on first use and cached per user in
//   $BBOE_CACHE_DIR, else $XDG_CACHE_HOME/bboe, else ~/.cache/bboe,
// as "<system>-<parameter hash, 16 hex digits>-v<format>-n<edges>-s<seed>.bboe". The file is
// written to a temporary name and renamed, so concurrent processes never see half a file. A
// cached file that fails to load (corrupted, old format) is regenerated, never used.

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/edge_bundle.h"
#include "systems/system.h"

namespace bboe {

inline constexpr std::uint64_t kDefaultBundleSeed = 20240917;

// The system's action set, one edge per action, when it has one (the official unicycle's 190
// maneuvers); otherwise the model's bundle_edges sampled edges (kDefaultBundleEdges unless it
// says otherwise). Seed kDefaultBundleSeed either way.
BundleGenerationOptions defaultBundleOptions(const System& system);

std::filesystem::path bundleCacheDirectory();
std::filesystem::path defaultBundlePath(const System& system);

// Thread-safe; each (system, parameters) is loaded or generated once per process and lives
// until the process ends.
const EdgeBundle& defaultBundle(const System& system);

}  // namespace bboe
