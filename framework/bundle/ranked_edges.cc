#include "framework/bundle/ranked_edges.h"

#include "framework/core/target_clones.h"

#include <algorithm>
#include <bit>
#include <numeric>

namespace bboe {
namespace {

constexpr int kBucketBits = 12;

}  // namespace

std::uint64_t rankingKey(double squared_distance, std::uint32_t position) {
  const auto distance_bits = std::bit_cast<std::uint32_t>(static_cast<float>(squared_distance));
  return (static_cast<std::uint64_t>(distance_bits) << 32) | position;
}

// AVX2 where the processor has it: the key pass runs over every near edge.
BBOE_AVX2_CLONES void RankedEdges::assign(const double* squared_distances, const std::uint32_t* edges, std::size_t count) {
  distances_ = squared_distances;
  edges_ = edges;
  count_ = count;
  // Equal keys fall to the lower position, so positions must follow edge order.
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
  keys_.resize(count);
  std::uint64_t smallest = ~std::uint64_t{0};
  std::uint64_t largest = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t key = rankingKey(distances_[i], static_cast<std::uint32_t>(i));
    keys_[i] = key;
    smallest = std::min(smallest, key);
    largest = std::max(largest, key);
  }
  smallest_bits_ = static_cast<std::uint32_t>(smallest >> 32);
  largest_bits_ = static_cast<std::uint32_t>(largest >> 32);
  placed_.clear();
  bucketed_ = false;
  fully_sorted_ = false;
  if (count > 0) {
    std::swap(keys_[0], keys_[smallest & 0xFFFFFFFFu]);  // rank 0 in place: every other key is larger
    placed_.push_back(0);
  }
}

RankedCandidate RankedEdges::rank(std::size_t k) {
  if (fully_sorted_) return candidateOf(keys_[k]);
  const auto after = std::lower_bound(placed_.begin(), placed_.end(), k);
  if (after != placed_.end() && *after == k) return candidateOf(keys_[k]);
  if (!bucketed_) {
    distributeIntoBuckets();
    return rank(k);
  }
  // Keys between the placed ranks around k, inside k's bucket, hold exactly those ranks.
  const auto bucket = std::upper_bound(bucket_start_.begin(), bucket_start_.end(), static_cast<std::uint32_t>(k)) - 1;
  const std::size_t lo = std::max<std::size_t>(*bucket, after == placed_.begin() ? 0 : *(after - 1) + 1);
  const std::size_t hi = std::min<std::size_t>(*(bucket + 1), after == placed_.end() ? count_ : *after);
  std::nth_element(keys_.begin() + static_cast<std::ptrdiff_t>(lo), keys_.begin() + static_cast<std::ptrdiff_t>(k),
                   keys_.begin() + static_cast<std::ptrdiff_t>(hi));
  placed_.insert(after, k);
  return candidateOf(keys_[k]);
}

void RankedEdges::distributeIntoBuckets() {
  // Buckets split the span of the keys' float bits evenly, so they follow the distances
  // actually present, however narrow their range.
  int shift = 0;
  while (((largest_bits_ - smallest_bits_) >> shift) >= (1u << kBucketBits)) ++shift;
  const auto bucketOf = [this, shift](std::uint64_t key) { return (static_cast<std::uint32_t>(key >> 32) - smallest_bits_) >> shift; };
  bucket_start_.assign((std::size_t{1} << kBucketBits) + 1, 0);
  for (const std::uint64_t key : keys_) ++bucket_start_[bucketOf(key) + 1];
  for (std::size_t b = 1; b < bucket_start_.size(); ++b) bucket_start_[b] += bucket_start_[b - 1];
  bucket_next_.assign(bucket_start_.begin(), bucket_start_.end() - 1);
  scratch_.resize(count_);
  for (const std::uint64_t key : keys_) scratch_[bucket_next_[bucketOf(key)]++] = key;
  keys_.swap(scratch_);
  placed_.clear();
  bucketed_ = true;
}

void RankedEdges::sortAll() {
  if (fully_sorted_) return;
  std::sort(keys_.begin(), keys_.end());
  fully_sorted_ = true;
}

}  // namespace bboe
