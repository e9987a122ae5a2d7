#pragma once
// Near edges ranked by distance to a desired state, ranked lazily: BestPropUsingEdgeBundle
// (paper Alg. 2) asks for rank 0, then N, 2N, ... and usually stops at the first. Rank 0 is
// one minimum scan. The first request for any other rank sorts all candidates at once with a
// stable LSD radix sort (four byte passes), which costs less than the comparison passes of
// repeated std::nth_element calls once a few ranks are needed (a wall in front of the target).
//
// The keys are 64-bit integers: the distance rounded to float (whose bits order like its value
// for non-negative numbers) above the candidate's position. Candidates are kept in ascending
// edge order, so equal keys are broken by edge index, and the lazy ranking and a full
// comparison sort agree exactly. The ranking order is thus that of the distances rounded to
// float (relative 6e-8); the reported distances stay exact.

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
  // Starts a new ranking from distances and their edges (ascending; null means 0..count-1),
  // building the keys and finding rank 0 in the same pass.
  void assign(const double* squared_distances, const std::uint32_t* edges, std::size_t count);

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }

  // The candidate of rank k (0: the closest): O(n) for the first request of a ranking, then
  // O(1). Distances must be non-negative and not NaN.
  const RankedCandidate& rank(std::size_t k);
  // Sorts every candidate at once (what the paper's SortEdges does; for comparison).
  void sortAll();
  // Candidate at storage position i, in no particular order: for uniform random picks.
  const RankedCandidate& at(std::size_t i) const { return items_[i]; }

 private:
  void buildKeys();
  void radixSort();
  const RankedCandidate& candidateOf(std::uint64_t key) const { return items_[key & 0xFFFFFFFFu]; }

  std::vector<RankedCandidate> items_;
  std::vector<std::uint64_t> keys_;  // built by the first rank() or sortAll() of a ranking
  std::vector<std::uint64_t> scratch_;  // the radix sort's second buffer
  bool keys_built_ = false;
  std::ptrdiff_t closest_ = -1;  // position in keys_ of rank 0 before any sort, -1 unknown
  bool fully_sorted_ = false;
};

}  // namespace bboe
