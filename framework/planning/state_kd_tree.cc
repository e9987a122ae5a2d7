#include "framework/planning/state_kd_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "framework/core/angles.h"

namespace bboe {
namespace {

// Points are stored scaled by the distance weights, so plain L2 in this space is the System's
// metric except across the angle wrap, which the image queries cover.
struct PointCloud {
  int dim = 0;
  std::vector<double> coords;  // row-major, dim per point

  std::size_t kdtree_get_point_count() const { return dim == 0 ? 0 : coords.size() / dim; }
  double kdtree_get_pt(std::size_t idx, std::size_t d) const { return coords[idx * dim + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Metric = nanoflann::L2_Simple_Adaptor<double, PointCloud>;

// The search code of one index per state dimension: a fixed dimension lets nanoflann keep its
// per-query distance vector on the stack (a heap allocation per sub-tree and query otherwise)
// and unroll its distance loops.
class IndexBase {
 public:
  virtual ~IndexBase() = default;
  virtual void addPoints(std::uint32_t first, std::uint32_t last) = 0;
  virtual void findNeighbors(nanoflann::KNNResultSet<double, std::uint32_t>& result, const double* query) const = 0;
  virtual void findNeighbors(nanoflann::RadiusResultSet<double, std::uint32_t>& result, const double* query) const = 0;
};

template <int kDim>
class FixedIndex final : public IndexBase {
 public:
  explicit FixedIndex(const PointCloud& cloud) : index_(kDim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
  void addPoints(std::uint32_t first, std::uint32_t last) override { index_.addPoints(first, last); }
  void findNeighbors(nanoflann::KNNResultSet<double, std::uint32_t>& result, const double* query) const override {
    index_.findNeighbors(result, query, nanoflann::SearchParams());
  }
  void findNeighbors(nanoflann::RadiusResultSet<double, std::uint32_t>& result, const double* query) const override {
    index_.findNeighbors(result, query, nanoflann::SearchParams());
  }

 private:
  nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, PointCloud, kDim, std::uint32_t> index_;
};

template <std::size_t... kDims>
std::unique_ptr<IndexBase> makeIndex(int dim, const PointCloud& cloud, std::index_sequence<kDims...>) {
  std::unique_ptr<IndexBase> index;
  (void)((dim == static_cast<int>(kDims) + 1 ? (index = std::make_unique<FixedIndex<static_cast<int>(kDims) + 1>>(cloud), true) : false) || ...);
  if (!index) throw std::logic_error("StateKdTree: state dimension " + std::to_string(dim) + " outside 1.." + std::to_string(kMaxStateDim));
  return index;
}

}  // namespace

struct StateKdTree::Impl {
  explicit Impl(const System& s)
      : index(makeIndex(s.stateDim(), cloud, std::make_index_sequence<kMaxStateDim>{})) {
    cloud.dim = s.stateDim();
    weights.resize(cloud.dim);
    for (int i = 0; i < cloud.dim; ++i) weights[i] = s.distanceWeights()[i];
    for (int a : s.angleIndices()) angles.push_back(a);
  }

  void embed(const State& x, double* out) const {
    for (int i = 0; i < cloud.dim; ++i) out[i] = weights[i] * x[i];
    for (int a : angles) out[a] = weights[a] * wrapAngle(x[a]);
  }

  // Calls visit(query) for the query and every image whose shifted angle lies within
  // `reach` (scaled) of the query's own wrap boundary.
  template <class Visit>
  void forEachImage(const double* q, double reach, Visit&& visit) const {
    double image[kMaxStateDim];
    std::copy(q, q + cloud.dim, image);
    const int n = static_cast<int>(angles.size());
    int combos = 1;
    for (int i = 0; i < n; ++i) combos *= 3;
    for (int c = 0; c < combos; ++c) {
      int code = c;
      bool needed = true;
      for (int i = 0; i < n; ++i) {
        const int shift = code % 3 - 1;  // -1, 0, +1 turns
        code /= 3;
        const int a = angles[i];
        const double w = weights[a];
        const double boundary = w * std::numbers::pi - std::abs(q[a]);  // distance to the wrap
        if (shift != 0 && (reach < boundary || (shift > 0) == (q[a] > 0))) needed = false;
        image[a] = q[a] + shift * 2.0 * std::numbers::pi * w;
      }
      if (needed) visit(image);
    }
  }

  PointCloud cloud;
  std::unique_ptr<IndexBase> index;
  std::vector<double> weights;
  std::vector<int> angles;
};

StateKdTree::StateKdTree(const System& system) : impl_(std::make_unique<Impl>(system)) {}
StateKdTree::~StateKdTree() = default;
StateKdTree::StateKdTree(StateKdTree&&) noexcept = default;
StateKdTree& StateKdTree::operator=(StateKdTree&&) noexcept = default;

void StateKdTree::add(const State& x) {
  const std::size_t n = size();
  impl_->cloud.coords.resize((n + 1) * impl_->cloud.dim);
  impl_->embed(x, &impl_->cloud.coords[n * impl_->cloud.dim]);
  impl_->index->addPoints(static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n));
}

std::size_t StateKdTree::size() const { return impl_->cloud.kdtree_get_point_count(); }

int StateKdTree::nearest(const State& x) const {
  if (size() == 0) return -1;
  double q[kMaxStateDim];
  impl_->embed(x, q);
  std::uint32_t best = 0;
  double best_sq = std::numeric_limits<double>::infinity();
  auto search = [&](const double* point) {
    std::uint32_t idx = 0;
    double d_sq = 0.0;
    nanoflann::KNNResultSet<double, std::uint32_t> result(1);
    result.init(&idx, &d_sq);
    impl_->index->findNeighbors(result, point);
    if (result.size() == 1 && (d_sq < best_sq || (d_sq == best_sq && idx < best))) {
      best_sq = d_sq;
      best = idx;
    }
  };
  search(q);
  // Only images that could beat the plain answer need a search.
  impl_->forEachImage(q, std::sqrt(best_sq), [&](const double* image) {
    if (!std::equal(image, image + impl_->cloud.dim, q)) search(image);
  });
  return static_cast<int>(best);
}

void StateKdTree::withinRadius(const State& x, double radius, std::vector<int>& out) const {
  out.clear();
  if (size() == 0) return;
  double q[kMaxStateDim];
  impl_->embed(x, q);
  // nanoflann keeps points strictly inside its (squared) radius; the nudge includes the boundary.
  const double r_sq = radius * radius * (1.0 + 1e-12) + 1e-300;
  thread_local std::vector<std::pair<std::uint32_t, double>> hits;  // no allocation per query
  impl_->forEachImage(q, radius, [&](const double* image) {
    nanoflann::RadiusResultSet<double, std::uint32_t> result(r_sq, hits);
    impl_->index->findNeighbors(result, image);
    for (const auto& [idx, d_sq] : hits) out.push_back(static_cast<int>(idx));
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace bboe
