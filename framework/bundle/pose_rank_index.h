#pragma once
// Rank 0 of beta_near_sorted without scanning the bundle, for systems whose state is a pose
// only (every edge is near every state). A KD-tree (nanoflann, inside the .cc) over each
// edge's weighted frame-local point (w_x x, w_y y, w_yaw yaw) is Euclidean. Each point is held
// twice, at its yaw and at its image one turn away on the other side of the wrap, so the
// weighted distance with yaw wrap is the nearer of an edge's two points and one query finds
// it: 1.5 us against 2.1 us for two queries over single points (10k edges,
// BM_BiasedQueryRankZero), for twice the build time and 50 more bytes per edge.

#include <cstdint>
#include <memory>
#include <vector>

namespace bboe {

struct PoseIndexMatch {
  std::uint32_t edge = 0;
  double squared_distance = 0.0;  // the tree's, in weighted coordinates
};

class PoseRankIndex {
 public:
  // columns[c][i]: component c (x, y, yaw in [-pi, pi)) of edge i's point; weights per component.
  PoseRankIndex(const double* const columns[3], std::size_t count, const double weights[3]);
  ~PoseRankIndex();
  PoseRankIndex(const PoseRankIndex&) = delete;
  PoseRankIndex& operator=(const PoseRankIndex&) = delete;

  std::size_t size() const { return points_.size() / 6; }
  std::size_t memoryBytes() const;

  // The k nearest points to the frame-local target (x, y, yaw in [-pi, pi)), as edges
  // appended to `out` (an edge can appear twice, by its two yaw images). `bound` receives a squared
  // distance below which no edge outside `out` lies (infinity when `out` holds every edge).
  void nearest(const double target[3], std::size_t k, std::vector<PoseIndexMatch>& out, double& bound) const;

 private:
  struct Tree;
  std::vector<double> points_;  // weighted, point i at [3 i, 3 i + 3), its yaw image after all points
  double weights_[3];
  std::unique_ptr<Tree> tree_;
};

}  // namespace bboe
