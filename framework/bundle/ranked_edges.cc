#include "framework/bundle/ranked_edges.h"

#include <algorithm>

namespace bboe {

void RankedEdges::reset(std::size_t count) {
  items_.resize(count);
  settled_.clear();
  fully_sorted_ = false;
}

const RankedCandidate& RankedEdges::rank(std::size_t k) {
  if (fully_sorted_) return items_[k];
  const auto next = std::lower_bound(settled_.begin(), settled_.end(), k);
  if (next != settled_.end() && *next == k) return items_[k];
  // Only the slice between the neighbouring settled positions can hold rank k.
  const std::size_t lo = next == settled_.begin() ? 0 : *(next - 1) + 1;
  const std::size_t hi = next == settled_.end() ? items_.size() : *next;
  const auto begin = items_.begin();
  if (k == lo) {
    // The smallest of the slice (rank 0 above all, the one that usually succeeds): one
    // comparison per candidate, several times cheaper than nth_element.
    std::iter_swap(begin + static_cast<std::ptrdiff_t>(k),
                   std::min_element(begin + static_cast<std::ptrdiff_t>(lo), begin + static_cast<std::ptrdiff_t>(hi)));
  } else {
    std::nth_element(begin + static_cast<std::ptrdiff_t>(lo), begin + static_cast<std::ptrdiff_t>(k),
                     begin + static_cast<std::ptrdiff_t>(hi));
  }
  settled_.insert(next, k);
  return items_[k];
}

void RankedEdges::sortAll() {
  if (fully_sorted_) return;
  std::sort(items_.begin(), items_.end());
  fully_sorted_ = true;
}

}  // namespace bboe
