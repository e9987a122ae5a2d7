#include "framework/bundle/non_pose_index.h"

#include <algorithm>
#include <bit>
#include <nanoflann.hpp>

namespace bboe {

// nanoflann's dataset adaptor interface over the flat point array.
struct NonPosePointIndex::Tree {
  struct Points {
    const NonPosePointIndex* owner;
    std::size_t kdtree_get_point_count() const { return owner->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return owner->point(i)[d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, -1,
                                                     std::uint32_t>;

  Tree(const NonPosePointIndex* owner, int dim)
      : points{owner}, kd_tree(dim, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    kd_tree.buildIndex();
  }
  Points points;
  KdTree kd_tree;
};

NonPosePointIndex::NonPosePointIndex(int dim, std::vector<double> points)
    : dim_(dim), points_(std::move(points)), tree_(std::make_unique<Tree>(this, dim)) {}

NonPosePointIndex::~NonPosePointIndex() = default;

void NonPosePointIndex::within(const double* query, double radius, IndexMatches& scratch,
                               std::vector<std::uint32_t>& out) const {
  // L2_Simple_Adaptor compares squared distances.
  tree_->kd_tree.radiusSearch(query, radius * radius, scratch, nanoflann::SearchParams(32, 0.0f, false));
  out.clear();
  // The tree's visiting order is an implementation detail; callers get edge order. Many
  // matches are put in order through a bitmap over all points (a scan of size / 64 words),
  // which costs far less than sorting them; a few are simply sorted.
  const std::size_t words = (size() + 63) / 64;
  if (scratch.size() * 16 < words) {
    for (const auto& match : scratch) out.push_back(match.first);
    std::sort(out.begin(), out.end());
    return;
  }
  thread_local std::vector<std::uint64_t> bits;
  if (bits.size() < words) bits.resize(words, 0);  // all zero between calls
  for (const auto& match : scratch) bits[match.first >> 6] |= std::uint64_t{1} << (match.first & 63);
  for (std::size_t w = 0; w < words; ++w) {
    for (std::uint64_t b = bits[w]; b != 0; b &= b - 1) out.push_back(static_cast<std::uint32_t>(64 * w + std::countr_zero(b)));
    bits[w] = 0;
  }
}

}  // namespace bboe
