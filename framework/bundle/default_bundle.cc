#include "framework/bundle/default_bundle.h"

#include <fmt/core.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <cstdio>
#include <mutex>
#include <utility>

#include "framework/bundle/bundle_file.h"
#include "framework/bundle/bundle_generator.h"
#include "framework/core/input_error.h"

namespace bboe {
namespace {

const char* nonEmptyEnv(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && value[0] != '\0' ? value : nullptr;
}

}  // namespace

std::filesystem::path bundleCacheDirectory() {
  if (const char* dir = nonEmptyEnv("BBOE_CACHE_DIR")) return dir;
  if (const char* xdg = nonEmptyEnv("XDG_CACHE_HOME")) return std::filesystem::path(xdg) / "bboe";
  if (const char* home = nonEmptyEnv("HOME")) return std::filesystem::path(home) / ".cache" / "bboe";
  throw InputError("", "BBOE_CACHE_DIR", "no cache folder: set BBOE_CACHE_DIR, XDG_CACHE_HOME or HOME");
}

BundleGenerationOptions defaultBundleOptions(const System& system) {
  BundleGenerationOptions options{system.description().bundle_edges, kDefaultBundleSeed, {}};
  if (!system.actionGrid().empty()) options = {actionCount(system.actionGrid()), kDefaultBundleSeed, system.actionGrid()};
  options.extreme_fractions = system.description().bundle_extreme_fractions;
  return options;
}

// The parameter hash covers the action grid, so a grid's bundle never stands for another's.
std::filesystem::path defaultBundlePath(const System& system) {
  const BundleGenerationOptions options = defaultBundleOptions(system);
  return bundleCacheDirectory() / fmt::format("{}-{:016x}-v{}-n{}-s{}.bboe", system.name(), system.parameterHash(),
                                              kBundleFormatVersion, options.edges, options.seed);
}

const EdgeBundle& defaultBundle(const System& system) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::uint64_t>, std::unique_ptr<const EdgeBundle>> bundles;

  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = bundles[{system.name(), system.parameterHash()}];
  if (slot) return *slot;

  const std::filesystem::path path = defaultBundlePath(system);
  std::error_code error;
  if (std::filesystem::exists(path, error)) {
    try {
      slot = std::make_unique<const EdgeBundle>(loadBundle(path.string(), system));
      return *slot;
    } catch (const InputError&) {
      // Fall through: a damaged cache entry is replaced by a fresh one.
    }
  }
  // Said once per cache entry: the first run on a machine is slower, and leaves a file behind.
  fmt::print(stderr, "bboe: generating the default bundle of {} ({} edges) into {}\n", system.name(),
             defaultBundleOptions(system).edges, path.string());
  EdgeBundle generated = generateBundle(system, defaultBundleOptions(system));
  std::filesystem::create_directories(path.parent_path(), error);
  if (error) throw InputError(path.parent_path().string(), "", "cannot create the bundle cache: " + error.message());
  saveBundle(generated, path.string());
  slot = std::make_unique<const EdgeBundle>(std::move(generated));
  return *slot;
}

}  // namespace bboe
