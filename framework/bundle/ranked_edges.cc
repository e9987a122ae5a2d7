#include "framework/bundle/ranked_edges.h"

#include <algorithm>
#include <bit>

namespace bboe {

void RankedEdges::reset(std::size_t count) {
  items_.resize(count);
  keys_built_ = false;
  settled_.clear();
  fully_sorted_ = false;
}

void RankedEdges::buildKeys() {
  // Equal keys must fall to the lower edge index; BundleQuery fills candidates in edge order.
  const auto by_edge = [](const RankedCandidate& a, const RankedCandidate& b) { return a.edge < b.edge; };
  if (!std::is_sorted(items_.begin(), items_.end(), by_edge)) std::sort(items_.begin(), items_.end(), by_edge);
  keys_.resize(items_.size());
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const auto distance_bits = std::bit_cast<std::uint32_t>(static_cast<float>(items_[i].squared_distance));
    keys_[i] = (static_cast<std::uint64_t>(distance_bits) << 32) | static_cast<std::uint32_t>(i);
  }
  keys_built_ = true;
}

const RankedCandidate& RankedEdges::rank(std::size_t k) {
  if (!keys_built_) buildKeys();
  if (fully_sorted_) return candidateOf(keys_[k]);
  const auto next = std::lower_bound(settled_.begin(), settled_.end(), k);
  if (next != settled_.end() && *next == k) return candidateOf(keys_[k]);
  // Only the slice between the neighbouring settled positions can hold rank k.
  const auto lo = static_cast<std::ptrdiff_t>(next == settled_.begin() ? 0 : *(next - 1) + 1);
  const auto hi = static_cast<std::ptrdiff_t>(next == settled_.end() ? keys_.size() : *next);
  const auto begin = keys_.begin();
  if (static_cast<std::ptrdiff_t>(k) == lo) {
    // The smallest of the slice (rank 0 above all, the one that usually succeeds): one pass.
    std::iter_swap(begin + lo, std::min_element(begin + lo, begin + hi));
  } else {
    std::nth_element(begin + lo, begin + static_cast<std::ptrdiff_t>(k), begin + hi);
  }
  settled_.insert(next, k);
  return candidateOf(keys_[k]);
}

void RankedEdges::sortAll() {
  if (!keys_built_) buildKeys();
  if (fully_sorted_) return;
  std::sort(keys_.begin(), keys_.end());
  fully_sorted_ = true;
}

}  // namespace bboe
