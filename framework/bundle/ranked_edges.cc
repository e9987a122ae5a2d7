#include "framework/bundle/ranked_edges.h"

#include <algorithm>
#include <array>
#include <bit>

namespace bboe {

void RankedEdges::reset(std::size_t count) {
  items_.resize(count);
  keys_built_ = false;
  closest_ = -1;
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
  if (!fully_sorted_ && k == 0) {
    if (closest_ < 0) closest_ = std::min_element(keys_.begin(), keys_.end()) - keys_.begin();
    return candidateOf(keys_[closest_]);
  }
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
  if (!keys_built_) buildKeys();
  if (fully_sorted_) return;
  std::sort(keys_.begin(), keys_.end());
  fully_sorted_ = true;
}

}  // namespace bboe
