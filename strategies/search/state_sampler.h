#pragma once
// Uniform random states: (x, y) in the world's bounds, every other component in its bounds.

#include "framework/core/random.h"
#include "framework/core/types.h"
#include "framework/geometry/polygon.h"
#include "systems/system.h"

namespace bboe {

inline State sampleState(const System& system, const Aabb& world, Rng& rng) {
  State x(system.stateDim());
  x[0] = rng.uniform(world.min_x, world.max_x);
  x[1] = rng.uniform(world.min_y, world.max_y);
  for (int i = 2; i < system.stateDim(); ++i) x[i] = rng.uniform(system.stateBounds().lower[i], system.stateBounds().upper[i]);
  return x;
}

}  // namespace bboe
