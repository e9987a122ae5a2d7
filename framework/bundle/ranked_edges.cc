#include "framework/bundle/ranked_edges.h"

#include "framework/core/target_clones.h"

#include <algorithm>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <bit>
#include <numeric>

namespace bboe {
namespace {

constexpr int kBucketBits = 12;
constexpr std::size_t kBuckets = std::size_t{1} << kBucketBits;
constexpr std::uint32_t kNotGathered = ~std::uint32_t{0};

std::uint32_t floatBits(double squared_distance) { return std::bit_cast<std::uint32_t>(static_cast<float>(squared_distance)); }
std::uint64_t keyOf(std::uint32_t bits, std::size_t position) { return (static_cast<std::uint64_t>(bits) << 32) | position; }

}  // namespace

std::uint64_t rankingKey(double squared_distance, std::uint32_t position) { return keyOf(floatBits(squared_distance), position); }

// AVX2 where the processor has it: this pass runs over every near edge.
BBOE_AVX2_CLONES void RankedEdges::assign(const double* squared_distances, const std::uint32_t* edges, std::size_t count) {
  distances_ = squared_distances;
  edges_ = edges;
  count_ = count;
  // Equal distances fall to the lower position, so positions must follow edge order.
  if (edges && !std::is_sorted(edges, edges + count)) {
    std::vector<std::size_t> order(count);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [edges](std::size_t a, std::size_t b) { return edges[a] < edges[b]; });
    sorted_distances_.resize(count);
    sorted_edges_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      sorted_distances_[i] = squared_distances[order[i]];
      sorted_edges_[i] = edges[order[i]];
    }
    distances_ = sorted_distances_.data();
    edges_ = sorted_edges_.data();
  }
  float_bits_.resize(count);
  std::uint32_t smallest = ~std::uint32_t{0};
  std::uint32_t largest = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t bits = floatBits(distances_[i]);
    float_bits_[i] = bits;
    smallest = std::min(smallest, bits);
    largest = std::max(largest, bits);
  }
  smallest_bits_ = smallest;
  largest_bits_ = largest;
  const auto first_smallest = std::find(float_bits_.begin(), float_bits_.end(), smallest);
  rank_zero_key_ = keyOf(smallest, static_cast<std::size_t>(first_smallest - float_bits_.begin()));
  for (const std::uint32_t b : gathered_buckets_) gathered_at_[b] = kNotGathered;
  gathered_buckets_.clear();
  gathered_.clear();
  counted_ = false;
  fully_sorted_ = false;
}

RankedCandidate RankedEdges::rank(std::size_t k, std::size_t stride) {
  if (fully_sorted_) return candidateOf(all_sorted_[k]);
  if (k == 0) return candidateOf(rank_zero_key_);
  if (!counted_) countIntoBuckets();
  const auto bucket = static_cast<std::size_t>(
      std::upper_bound(bucket_start_.begin(), bucket_start_.end(), static_cast<std::uint32_t>(k)) - bucket_start_.begin() - 1);
  if (gathered_at_[bucket] == kNotGathered) gatherBuckets(k, stride);
  return candidateOf(gathered_[gathered_at_[bucket] + (k - bucket_start_[bucket])]);
}

void RankedEdges::countIntoBuckets() {
  // Buckets split the span of the float bits evenly, so they follow the distances actually
  // present, however narrow their range.
  bucket_shift_ = 0;
  while (((largest_bits_ - smallest_bits_) >> bucket_shift_) >= kBuckets) ++bucket_shift_;
  bucket_start_.assign(kBuckets + 1, 0);
  // Locals, so that the counts' stores need not be assumed to alias the bits or the span.
  std::uint32_t* counts = bucket_start_.data() + 1;
  const std::uint32_t* bits = float_bits_.data();
  const std::uint32_t smallest = smallest_bits_;
  const int shift = bucket_shift_;
  // Two interleaved counts: neighbours that share a bucket do not wait on each other's store.
  std::uint32_t odd[kBuckets] = {};
  std::size_t i = 0;
  for (; i + 2 <= count_; i += 2) {
    ++counts[(bits[i] - smallest) >> shift];
    ++odd[(bits[i + 1] - smallest) >> shift];
  }
  if (i < count_) ++counts[(bits[i] - smallest) >> shift];
  for (std::size_t b = 0; b < kBuckets; ++b) counts[b] += odd[b];
  std::partial_sum(bucket_start_.begin(), bucket_start_.end(), bucket_start_.begin());
  if (gathered_at_.size() != kBuckets) {
    gathered_at_.assign(kBuckets, kNotGathered);
    fill_.assign(kBuckets, 0);
  }
  counted_ = true;
}

namespace {

// Appends the key of every position in [begin, end) whose bucket is wanted to its bucket's slots.
struct BucketFilter {
  const std::uint32_t* bits;
  std::uint32_t smallest;
  int shift;
  const std::int32_t* wanted;  // per bucket: -1 wanted, 0 not
  std::uint32_t* fill;
  std::uint64_t* gathered;

  void scalar(std::size_t begin, std::size_t end) const {
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t b = (bits[i] - smallest) >> shift;
      if (wanted[b] != 0) gathered[fill[b]++] = keyOf(bits[i], i);
    }
  }

#if defined(__x86_64__)
  // Eight positions per step: their wanted flags come from one gather, and the few wanted
  // positions (a skip rank's bucket holds a few keys of thousands) go through scalar().
  __attribute__((target("avx2"))) std::size_t avx2(std::size_t count) const {
    const __m256i low = _mm256_set1_epi32(static_cast<int>(smallest));
    const __m128i by = _mm_cvtsi32_si128(shift);
    std::size_t i = 0;
    for (; i + 8 <= count; i += 8) {
      const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(bits + i));
      const __m256i b = _mm256_srl_epi32(_mm256_sub_epi32(v, low), by);
      const __m256i flags = _mm256_i32gather_epi32(wanted, b, 4);
      auto lanes = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(flags)));
      while (lanes != 0) {
        const auto lane = static_cast<std::size_t>(std::countr_zero(lanes));
        scalar(i + lane, i + lane + 1);
        lanes &= lanes - 1;
      }
    }
    return i;
  }
#endif

  void run(std::size_t count) const {
    std::size_t done = 0;
#if defined(__x86_64__)
    if (__builtin_cpu_supports("avx2")) done = avx2(count);
#endif
    scalar(done, count);
  }
};

}  // namespace

void RankedEdges::gatherBuckets(std::size_t k, std::size_t stride) {
  std::int32_t wanted[kBuckets] = {};
  const std::size_t first_new = gathered_buckets_.size();
  std::size_t end = gathered_.size();
  auto bucket = bucket_start_.begin();
  for (std::size_t r = k; r < count_; r += stride) {
    bucket = std::upper_bound(bucket, bucket_start_.end(), static_cast<std::uint32_t>(r)) - 1;
    const auto b = static_cast<std::size_t>(bucket - bucket_start_.begin());
    if (gathered_at_[b] == kNotGathered) {
      gathered_at_[b] = static_cast<std::uint32_t>(end);
      fill_[b] = static_cast<std::uint32_t>(end);
      end += bucket_start_[b + 1] - bucket_start_[b];
      gathered_buckets_.push_back(static_cast<std::uint32_t>(b));
      wanted[b] = -1;
    }
    if (stride == 0) break;
  }
  gathered_.resize(end);
  BucketFilter{float_bits_.data(), smallest_bits_, bucket_shift_, wanted, fill_.data(), gathered_.data()}.run(count_);
  for (std::size_t j = first_new; j < gathered_buckets_.size(); ++j) {
    const std::uint32_t b = gathered_buckets_[j];
    std::sort(gathered_.begin() + gathered_at_[b], gathered_.begin() + fill_[b]);
  }
}

void RankedEdges::sortAll() {
  if (fully_sorted_) return;
  all_sorted_.resize(count_);
  for (std::size_t i = 0; i < count_; ++i) all_sorted_[i] = keyOf(float_bits_[i], i);
  std::sort(all_sorted_.begin(), all_sorted_.end());
  fully_sorted_ = true;
}

}  // namespace bboe
