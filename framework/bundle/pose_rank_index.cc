#include "framework/bundle/pose_rank_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <numbers>

namespace bboe {

namespace {
// Leaves of 24 points query 10k-edge bundles in 2.1 us against 3.0 us at 4 and 2.4 us at 10
// (BM_BiasedQueryRankZero; the targets are often outside the cloud of edge ends, where a
// tree prunes little and short leaf loops win).
constexpr std::size_t kLeafSize = 24;
}  // namespace

struct PoseRankIndex::Tree {
  struct Points {
    const std::vector<double>* points;
    std::size_t kdtree_get_point_count() const { return points->size() / 3; }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[3 * i + d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, 3, std::uint32_t>;

  explicit Tree(const std::vector<double>* p) : points{p}, kd_tree(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {
    kd_tree.buildIndex();
  }
  Points points;
  KdTree kd_tree;
};

PoseRankIndex::PoseRankIndex(const double* const columns[3], std::size_t count, const double weights[3])
    : points_(6 * count), weights_{weights[0], weights[1], weights[2]} {
  // Point i and, at i + count, its image one turn away on the other side of the wrap.
  const double turn = 2.0 * std::numbers::pi;
  for (std::size_t i = 0; i < count; ++i) {
    const double yaw = columns[2][i];
    const double image_yaw = yaw < 0.0 ? yaw + turn : yaw - turn;
    for (int c = 0; c < 3; ++c) {
      points_[3 * i + c] = weights[c] * columns[c][i];
      points_[3 * (count + i) + c] = weights[c] * (c == 2 ? image_yaw : columns[c][i]);
    }
  }
  tree_ = std::make_unique<Tree>(&points_);
}

PoseRankIndex::~PoseRankIndex() = default;

std::size_t PoseRankIndex::memoryBytes() const {
  // Points and images, the tree's index permutation and about one node per 12 points (leaves of up to 24).
  return points_.capacity() * sizeof(double) + 2 * size() * sizeof(std::uint32_t) + 2 * size() / 12 * 80;
}

void PoseRankIndex::nearest(const double target[3], std::size_t k, std::vector<PoseIndexMatch>& out, double& bound) const {
  bound = std::numeric_limits<double>::infinity();
  const std::size_t points = points_.size() / 3;
  k = std::min(k, points);
  if (k == 0) return;
  // For yaw a and target t in [-pi, pi), the wrapped difference is a - t or that of a's image
  // (a + 2 pi for a < 0, a - 2 pi otherwise), whichever is smaller: one query sees both.
  thread_local std::vector<std::uint32_t> indices;
  thread_local std::vector<double> distances;
  indices.resize(k);
  distances.resize(k);
  const double query[3] = {weights_[0] * target[0], weights_[1] * target[1], weights_[2] * target[2]};
  const std::size_t found = tree_->kd_tree.knnSearch(query, k, indices.data(), distances.data());
  for (std::size_t j = 0; j < found; ++j) out.push_back({static_cast<std::uint32_t>(indices[j] % size()), distances[j]});
  if (found == k && k < points) bound = distances[k - 1];
}

}  // namespace bboe
