#include "framework/bundle/checksum.h"

#include <cstring>
#include <initializer_list>

#include "framework/core/random.h"

namespace bboe {
namespace {

constexpr std::uint64_t kFnvOffsetBasis = 0xCBF29CE484222325ull;
constexpr std::uint64_t kFnvPrime = 0x100000001B3ull;

std::uint64_t loadWord(const unsigned char* p) {
  std::uint64_t word;
  std::memcpy(&word, p, sizeof word);  // the file format is little-endian, as is every host we build on
  return word;
}

}  // namespace

std::uint64_t bundleChecksum(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint64_t lane[4] = {kFnvOffsetBasis, kFnvOffsetBasis + 1, kFnvOffsetBasis + 2, kFnvOffsetBasis + 3};
  const std::size_t words = size / 8;
  std::size_t w = 0;
  for (; w + 4 <= words; w += 4) {
    for (int j = 0; j < 4; ++j) lane[j] = (lane[j] ^ loadWord(bytes + 8 * (w + j))) * kFnvPrime;
  }
  for (; w < words; ++w) lane[w % 4] = (lane[w % 4] ^ loadWord(bytes + 8 * w)) * kFnvPrime;
  for (std::size_t b = 8 * words; b < size; ++b) lane[0] = (lane[0] ^ bytes[b]) * kFnvPrime;

  std::uint64_t hash = kFnvOffsetBasis;
  for (std::uint64_t value : {lane[0], lane[1], lane[2], lane[3], static_cast<std::uint64_t>(size)}) {
    hash = (hash ^ value) * kFnvPrime;
  }
  return SplitMix64::mix(hash);
}

}  // namespace bboe
