#pragma once
// Rank 0 of beta_near_sorted without scanning the bundle, for systems whose state is a pose
// only (every edge is near every state). A KD-tree (nanoflann, inside the .cc) over each
// edge's weighted frame-local point (w_x x, w_y y, w_yaw yaw) is Euclidean, so the weighted
// distance with yaw wrap is the nearer of two queries: at the target's yaw and at its yaw
// moved by one turn toward the other side of the wrap.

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

  std::size_t size() const { return points_.size() / 3; }
  std::size_t memoryBytes() const;

  // The k nearest edges to the frame-local target (x, y, yaw in [-pi, pi)) in each of the two
  // yaw images, appended to `out` (an edge can appear twice). `bound` receives a squared
  // distance below which no edge outside `out` lies (infinity when `out` holds every edge).
  void nearest(const double target[3], std::size_t k, std::vector<PoseIndexMatch>& out, double& bound) const;

 private:
  struct Tree;
  std::vector<double> points_;  // weighted, point i at [3 i, 3 i + 3)
  double weights_[3];
  std::unique_ptr<Tree> tree_;
};

}  // namespace bboe
