#pragma once
// Near edges ranked by distance to a desired state, ranked lazily: BestPropUsingEdgeBundle
// (paper Alg. 2) asks for rank 0, then N, 2N, ... and usually stops at the first, so rank(k)
// partitions only the part of the candidates that still holds rank k (std::nth_element)
// instead of sorting all of them. Ties are broken by edge index, so the lazy ranking and a
// full sort agree exactly.

#include <cstdint>
#include <vector>

namespace bboe {

struct RankedCandidate {
  double squared_distance = 0.0;
  std::uint32_t edge = 0;

  friend bool operator<(const RankedCandidate& a, const RankedCandidate& b) {
    return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance && a.edge < b.edge);
  }
  friend bool operator==(const RankedCandidate&, const RankedCandidate&) = default;
};

class RankedEdges {
 public:
  // Starts a new ranking of `count` candidates, filled through candidates(); keeps capacity.
  void reset(std::size_t count);
  std::vector<RankedCandidate>& candidates() { return items_; }

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }

  // The candidate of rank k (0: the closest). Amortised O(size of the unpartitioned slice).
  const RankedCandidate& rank(std::size_t k);
  // Sorts every candidate at once (what the paper's SortEdges does; for comparison).
  void sortAll();
  // Candidate at storage position i, in no particular order: for uniform random picks.
  const RankedCandidate& at(std::size_t i) const { return items_[i]; }

 private:
  std::vector<RankedCandidate> items_;
  // Positions whose candidate is final: all before are <= it and all after >= it. Sorted.
  std::vector<std::size_t> settled_;
  bool fully_sorted_ = false;
};

}  // namespace bboe
