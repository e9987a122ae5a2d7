#pragma once
// Near edges ranked by distance to a desired state, ranked lazily: BestPropUsingEdgeBundle
// (paper Alg. 2) asks for rank 0, then N, 2N, ... Rank 0 is found in the pass that makes the
// keys. The first other rank distributes the keys into 4096 buckets that split the span of
// their float bits evenly (a counting pass and a scatter pass), which orders the buckets;
// each rank is then one selection (std::nth_element) inside its bucket, between the ranks
// already placed there. All M ranks of an expansion cost three passes over the keys plus M
// selections over a few keys each, never a full sort.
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

// The ranking key of a candidate: its distance rounded to float, then its position.
std::uint64_t rankingKey(double squared_distance, std::uint32_t position);

class RankedEdges {
 public:
  // Starts a new ranking of `count` candidates. `squared_distances` and `edges` (null: edges
  // 0..count-1) are read in place, so they must outlive the ranking unchanged (BundleQuery
  // keeps them in its workspace). Keys and rank 0 are built in the same pass.
  void assign(const double* squared_distances, const std::uint32_t* edges, std::size_t count);

  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }

  // The candidate of rank k (0: the closest): O(1) for rank 0 and for ranks already asked
  // for, otherwise one selection over the gap between the nearest placed ranks around k.
  // Distances must be non-negative and not NaN.
  RankedCandidate rank(std::size_t k);
  // Sorts every candidate with std::sort (what the paper's SortEdges does; for comparison).
  void sortAll();
  // Candidate at storage position i, in no particular order: for uniform random picks.
  RankedCandidate at(std::size_t i) const { return {distances_[i], edges_ ? edges_[i] : static_cast<std::uint32_t>(i)}; }

 private:
  RankedCandidate candidateOf(std::uint64_t key) const { return at(key & 0xFFFFFFFFu); }

  const double* distances_ = nullptr;
  const std::uint32_t* edges_ = nullptr;
  std::size_t count_ = 0;
  // Copies in edge order, used only when the caller's edges are not ascending.
  std::vector<double> sorted_distances_;
  std::vector<std::uint32_t> sorted_edges_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint64_t> scratch_;
  // The first position of each bucket (4097 entries), and distributeIntoBuckets' scratch.
  std::vector<std::uint32_t> bucket_start_;
  std::vector<std::uint32_t> bucket_next_;
  bool bucketed_ = false;
  std::uint32_t smallest_bits_ = 0;  // float bits of the smallest and largest distance
  std::uint32_t largest_bits_ = 0;
  // Ranks whose key is in place (keys before are smaller, keys after larger), ascending.
  std::vector<std::size_t> placed_;
  bool fully_sorted_ = false;

  void distributeIntoBuckets();
};

}  // namespace bboe
