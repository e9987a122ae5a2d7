#include "strategies/ompl/ompl_seed.h"

#include <mutex>
#include <optional>
#include <ompl/util/RandomNumbers.h>

namespace bboe {
namespace {

std::mutex seed_mutex;
std::optional<std::uint64_t> seed_in_effect;  // set by the first omplSeedOnce

}  // namespace

bool omplSeedOnce(std::uint64_t seed) {
  std::lock_guard lock(seed_mutex);
  if (!seed_in_effect) {
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    // getSeed reports the generator's first seed, which setSeed only changes while no seed
    // has been handed out: comparing tells whether the request took effect.
    seed_in_effect = ompl::RNG::getSeed();
  }
  return *seed_in_effect == seed;
}

std::uint64_t omplProcessSeed() {
  std::lock_guard lock(seed_mutex);
  return seed_in_effect ? *seed_in_effect : ompl::RNG::getSeed();
}

}  // namespace bboe
