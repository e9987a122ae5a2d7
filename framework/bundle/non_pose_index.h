#pragma once
// A KD-tree (nanoflann, kept inside the .cc) over points of a few pose-invariant coordinates,
// answering "which edges lie within radius theta" without scanning every edge.

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace bboe {

// nanoflann's radius-search output; reused between queries so searches do not allocate.
using IndexMatches = std::vector<std::pair<std::uint32_t, double>>;

class NonPosePointIndex {
 public:
  // `points` holds point i's coordinates at [i * dim, (i + 1) * dim).
  NonPosePointIndex(int dim, std::vector<double> points);
  ~NonPosePointIndex();
  NonPosePointIndex(const NonPosePointIndex&) = delete;
  NonPosePointIndex& operator=(const NonPosePointIndex&) = delete;

  int dim() const { return dim_; }
  std::size_t size() const { return points_.size() / static_cast<std::size_t>(dim_); }
  const double* point(std::size_t i) const { return points_.data() + i * static_cast<std::size_t>(dim_); }

  // Indices of the points closer than `radius` (Euclidean, strict) to `query`, ascending.
  void within(const double* query, double radius, IndexMatches& scratch, std::vector<std::uint32_t>& out) const;

 private:
  struct Tree;
  int dim_;
  std::vector<double> points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace bboe
