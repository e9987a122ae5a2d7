#pragma once
// Near edges ranked by distance to a desired state, ranked lazily: BestPropUsingEdgeBundle
// (paper Alg. 2) asks for rank 0, then N, 2N, ... Rank 0 is found in the pass that rounds the
// distances. The first other rank counts the candidates into 4096 buckets that split the span
// of their float bits evenly, which orders the buckets; one filtering pass then gathers the
// buckets of that rank and of every rank the caller says it may ask next (a stride), and each
// gathered bucket is sorted. All M ranks of an expansion thus cost three passes over the
// candidates plus a sort of M small buckets, never a full sort, and no pass moves every key.
//
// The order is that of a 64-bit key: the distance rounded to float (whose bits order like its
// value for non-negative numbers) above the candidate's position. Candidates are kept in
// ascending edge order, so equal distances are broken by edge index, and the lazy ranking and
// a full comparison sort agree exactly. The ranking order is thus that of the distances rounded
// to float (relative 6e-8); the reported distances stay exact.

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
  // keeps them in its workspace). Rank 0 is found in the same pass that rounds the distances.
  void assign(const double* squared_distances, const std::uint32_t* edges, std::size_t count);

  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }

  // The candidate of rank k (0: the closest): O(1) for rank 0 and for ranks whose bucket is
  // gathered, otherwise one filtering pass. `stride` > 0 says ranks k + stride, k + 2 stride,
  // ... may be asked next: their buckets are gathered in the same pass.
  // Distances must be non-negative and not NaN.
  RankedCandidate rank(std::size_t k, std::size_t stride = 0);
  // Sorts every candidate with std::sort (what the paper's SortEdges does; for comparison).
  void sortAll();
  // Candidate at storage position i, in no particular order: for uniform random picks.
  RankedCandidate at(std::size_t i) const { return {distances_[i], edges_ ? edges_[i] : static_cast<std::uint32_t>(i)}; }

 private:
  RankedCandidate candidateOf(std::uint64_t key) const { return at(key & 0xFFFFFFFFu); }
  void countIntoBuckets();
  // Gathers, in one pass, the buckets holding rank k and ranks k + stride, ... not yet gathered.
  void gatherBuckets(std::size_t k, std::size_t stride);

  const double* distances_ = nullptr;
  const std::uint32_t* edges_ = nullptr;
  std::size_t count_ = 0;
  // Copies in edge order, used only when the caller's edges are not ascending.
  std::vector<double> sorted_distances_;
  std::vector<std::uint32_t> sorted_edges_;
  std::vector<std::uint32_t> float_bits_;  // per position: the distance rounded to float, as bits
  std::uint32_t smallest_bits_ = 0;
  std::uint32_t largest_bits_ = 0;
  std::uint64_t rank_zero_key_ = 0;
  int bucket_shift_ = 0;
  bool counted_ = false;
  // The first rank of each bucket (4097 entries, the last one count_).
  std::vector<std::uint32_t> bucket_start_;
  // Where each gathered bucket's sorted keys begin in gathered_ (kNotGathered otherwise), and
  // which buckets are gathered, to reset them for the next ranking.
  std::vector<std::uint32_t> gathered_at_;
  std::vector<std::uint32_t> gathered_buckets_;
  std::vector<std::uint64_t> gathered_;
  std::vector<std::uint32_t> fill_;  // gatherBuckets' scratch: next free slot per bucket
  std::vector<std::uint64_t> all_sorted_;
  bool fully_sorted_ = false;
};

}  // namespace bboe
