#pragma once
// Counter-based random streams: each bundle edge draws from its own stream, derived from
// (seed, edge index), so generation is bit-identical whatever the thread count or order.

#include <cstdint>

namespace bboe {

// SplitMix64 (Steele, Lea, Flood 2014): a 64-bit state advanced by a constant and finalised by
// a bijective mixer. Chosen over <random> engines and distributions because its output, and the
// conversions below, are fully specified, so bundles are identical across standard libraries.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}

  // The stream of element `index` under `seed`: both go through the mixer so neighbouring
  // indices and seeds give unrelated streams.
  static SplitMix64 forElement(std::uint64_t seed, std::uint64_t index) {
    return SplitMix64(mix(mix(seed) ^ (index * 0xD1B54A32D192ED03ull)));
  }

  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix(state_);
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lower, double upper) { return lower + (upper - lower) * uniform01(); }
  // Uniform integer in [lower, upper] (Lemire's multiply-shift; the bias is below 2^-32).
  int uniformInt(int lower, int upper) {
    const auto range = static_cast<std::uint64_t>(upper - lower) + 1;
    return lower + static_cast<int>((static_cast<unsigned __int128>(next()) * range) >> 64);
  }

  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

}  // namespace bboe
