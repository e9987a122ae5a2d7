#include "framework/bundle/ranked_edges.h"

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>

namespace bboe {

void RankedEdges::assign(const double* squared_distances, const std::uint32_t* edges, std::size_t count) {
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
  for (std::size_t i = 0; i < count; ++i) {
    const auto distance_bits = std::bit_cast<std::uint32_t>(static_cast<float>(distances_[i]));
    keys_[i] = (static_cast<std::uint64_t>(distance_bits) << 32) | static_cast<std::uint32_t>(i);
    smallest = std::min(smallest, keys_[i]);
  }
  closest_ = count == 0 ? -1 : static_cast<std::ptrdiff_t>(smallest & 0xFFFFFFFFu);
  fully_sorted_ = false;
}

RankedCandidate RankedEdges::rank(std::size_t k) {
  if (!fully_sorted_ && k == 0) return at(static_cast<std::size_t>(closest_));
  radixSort();
  return candidateOf(keys_[k]);
}

void RankedEdges::radixSort() {
  if (fully_sorted_) return;
  fully_sorted_ = true;
  // keys_ is still in position order, so a stable sort on the distance bits alone (the upper
  // 32) is a sort on the whole key.
  const std::size_t n = keys_.size();
  scratch_.resize(n);
  for (int shift = 32; shift < 64; shift += 8) {
    std::array<std::uint32_t, 257> offset{};
    for (const std::uint64_t key : keys_) ++offset[((key >> shift) & 0xFFu) + 1];
    if (n == 0 || offset[((keys_.front() >> shift) & 0xFFu) + 1] == n) continue;  // one shared byte
    for (int b = 0; b < 256; ++b) offset[b + 1] += offset[b];
    for (const std::uint64_t key : keys_) scratch_[offset[(key >> shift) & 0xFFu]++] = key;
    keys_.swap(scratch_);
  }
}

void RankedEdges::sortAll() {
  if (fully_sorted_) return;
  std::sort(keys_.begin(), keys_.end());
  fully_sorted_ = true;
}

}  // namespace bboe
