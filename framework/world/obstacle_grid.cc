#include "framework/world/obstacle_grid.h"

#include <numeric>

namespace bboe {
namespace {

// Cells about as large as the typical obstacle, and no more cells than about two per obstacle:
// a query then scans a handful of cells holding a handful of obstacles each.
constexpr int kMaxCellsPerSide = 1024;

double cellSide(const Aabb& bounds, const std::vector<Aabb>& boxes) {
  const double width = bounds.max_x - bounds.min_x;
  const double height = bounds.max_y - bounds.min_y;
  if (boxes.empty()) return std::max(width, height);
  double extent_sum = 0.0;
  for (const Aabb& box : boxes) extent_sum += std::max(box.max_x - box.min_x, box.max_y - box.min_y);
  const double mean_extent = extent_sum / static_cast<double>(boxes.size());
  const double side_for_two_cells_each = std::sqrt(width * height / (2.0 * static_cast<double>(boxes.size())));
  const double finest = std::max(width, height) / kMaxCellsPerSide;
  return std::max({mean_extent, side_for_two_cells_each, finest});
}

}  // namespace

ObstacleGrid::ObstacleGrid(const Aabb& bounds, std::vector<Aabb> boxes) : bounds_(bounds), boxes_(std::move(boxes)) {
  const double side = cellSide(bounds_, boxes_);
  columns_ = std::clamp(static_cast<int>(std::ceil((bounds_.max_x - bounds_.min_x) / side)), 1, kMaxCellsPerSide);
  rows_ = std::clamp(static_cast<int>(std::ceil((bounds_.max_y - bounds_.min_y) / side)), 1, kMaxCellsPerSide);
  inverse_cell_width_ = columns_ / (bounds_.max_x - bounds_.min_x);
  inverse_cell_height_ = rows_ / (bounds_.max_y - bounds_.min_y);

  // Two passes (count, then fill) build the compressed cell lists.
  std::vector<int> count(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  lowest_cell_.reserve(boxes_.size());
  for (const Aabb& box : boxes_) {
    const Cell lowest{columnOf(box.min_x), rowOf(box.min_y)};
    lowest_cell_.push_back(lowest);
    for (int row = lowest.row; row <= rowOf(box.max_y); ++row)
      for (int column = lowest.column; column <= columnOf(box.max_x); ++column) ++count[row * columns_ + column + 1];
  }
  cell_begin_.resize(count.size());
  std::partial_sum(count.begin(), count.end(), cell_begin_.begin());
  cell_items_.resize(cell_begin_.back());
  std::vector<int> next(cell_begin_.begin(), cell_begin_.end() - 1);
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i) {
    const Aabb& box = boxes_[i];
    for (int row = lowest_cell_[i].row; row <= rowOf(box.max_y); ++row)
      for (int column = lowest_cell_[i].column; column <= columnOf(box.max_x); ++column)
        cell_items_[next[row * columns_ + column]++] = i;
  }
}

}  // namespace bboe
