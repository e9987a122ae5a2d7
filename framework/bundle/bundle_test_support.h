#pragma once
// Shared by the bundle tests and benchmarks: the built-in systems and a cluttered world.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe::testing {

const std::vector<std::string>& builtinSystemNames();
std::shared_ptr<const System> builtinSystem(const std::string& name);

// A 20 m x 20 m world centred on the origin with `count` random 0.2-0.8 m squares (fixed seed).
World clutteredWorld(int count, std::uint64_t seed);
// The same for the system's kind: for a spatial system 4 m tall (z in [-2, 2]) with as many
// random 0.2-0.8 m cubes centred within 1 m of z = 0.
World clutteredWorldFor(const System& system, int count, std::uint64_t seed);
// A 2 km world without obstacles, of the system's kind.
World openWorldFor(const System& system);

}  // namespace bboe::testing
