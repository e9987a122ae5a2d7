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

namespace {

std::uint64_t keyOf(double squared_distance, std::size_t position) {
  const auto distance_bits = std::bit_cast<std::uint32_t>(static_cast<float>(squared_distance));
  return (static_cast<std::uint64_t>(distance_bits) << 32) | static_cast<std::uint32_t>(position);
}

}  // namespace

void RankedEdges::assign(const double* squared_distances, const std::uint32_t* edges, std::size_t count) {
  items_.resize(count);
  keys_.resize(count);
  std::uint64_t smallest = ~std::uint64_t{0};
  for (std::size_t i = 0; i < count; ++i) {
    items_[i] = {squared_distances[i], edges ? edges[i] : static_cast<std::uint32_t>(i)};
    keys_[i] = keyOf(squared_distances[i], i);
    smallest = std::min(smallest, keys_[i]);
  }
  keys_built_ = true;
  closest_ = count == 0 ? -1 : static_cast<std::ptrdiff_t>(smallest & 0xFFFFFFFFu);
  fully_sorted_ = false;
}

void RankedEdges::buildKeys() {
  // Equal keys must fall to the lower edge index; BundleQuery fills candidates in edge order.
  const auto by_edge = [](const RankedCandidate& a, const RankedCandidate& b) { return a.edge < b.edge; };
  if (!std::is_sorted(items_.begin(), items_.end(), by_edge)) std::sort(items_.begin(), items_.end(), by_edge);
  keys_.resize(items_.size());
  for (std::size_t i = 0; i < items_.size(); ++i) keys_[i] = keyOf(items_[i].squared_distance, i);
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
