#pragma once
// BBoE's random numbers, with every draw written out here so that results do not depend on
// the standard library's engines or distributions:
// - SplitMix64: counter-based streams, one per element (a bundle edge), so that parallel
//   generation is bit-identical whatever the thread count or order;
// - Rng: xoshiro256** seeded through SplitMix64, the planners' sequential generator;
// - deriveSeed: independent seeds for families of streams (trials of a sweep).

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

// A seed for member `index` of the family `seed`, e.g. one per trial.
inline std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t index) {
  SplitMix64 stream(seed ^ (0xD1B54A32D192ED03ULL * (index + 1)));
  stream.next();
  return stream.next();
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    SplitMix64 seeder(seed);
    for (std::uint64_t& word : s_) word = seeder.next();
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n), n > 0, without modulo bias (Lemire's multiply-shift with rejection).
  std::uint64_t uniformIndex(std::uint64_t n) {
    const std::uint64_t limit = -n % n;  // 2^64 mod n
    for (;;) {
      const unsigned __int128 m = static_cast<unsigned __int128>(next()) * n;
      if (static_cast<std::uint64_t>(m) >= limit) return static_cast<std::uint64_t>(m >> 64);
    }
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace bboe
