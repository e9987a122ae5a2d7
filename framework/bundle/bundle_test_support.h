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

}  // namespace bboe::testing
