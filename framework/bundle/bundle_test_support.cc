#include "framework/bundle/bundle_test_support.h"

#include "framework/core/random.h"
#include "systems/system_registry.h"

namespace bboe::testing {

const std::vector<std::string>& builtinSystemNames() {
  static const std::vector<std::string> names = systemRegistry().names();
  return names;
}

std::shared_ptr<const System> builtinSystem(const std::string& name) { return systemRegistry().makeDefault(name); }

World clutteredWorld(int count, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Polygon> obstacles;
  for (int i = 0; i < count; ++i) {
    const double cx = rng.uniform(-9.5, 9.5);
    const double cy = rng.uniform(-9.5, 9.5);
    const double h = 0.5 * rng.uniform(0.2, 0.8);
    obstacles.push_back({{{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}}});
  }
  return World(Aabb{-10.0, -10.0, 10.0, 10.0}, std::move(obstacles));
}

World clutteredWorldFor(const System& system, int count, std::uint64_t seed) {
  if (!system.spatial()) return clutteredWorld(count, seed);
  SplitMix64 rng(seed);
  std::vector<Box3> cubes;
  for (int i = 0; i < count; ++i) {
    const double cx = rng.uniform(-9.5, 9.5);
    const double cy = rng.uniform(-9.5, 9.5);
    const double cz = rng.uniform(-1.0, 1.0);
    const double h = 0.5 * rng.uniform(0.2, 0.8);
    cubes.push_back({cx - h, cy - h, cz - h, cx + h, cy + h, cz + h});
  }
  return World::ofCuboids(Box3{-10.0, -10.0, -2.0, 10.0, 10.0, 2.0}, std::move(cubes));
}

World openWorldFor(const System& system) {
  if (system.spatial()) return World::ofCuboids(Box3{-1e3, -1e3, -1e3, 1e3, 1e3, 1e3}, {});
  return World(Aabb{-1e3, -1e3, 1e3, 1e3}, {});
}

}  // namespace bboe::testing
