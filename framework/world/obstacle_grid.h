#pragma once
// Broad phase for World: a uniform grid over the bounds whose cells list the obstacles whose
// bounding box overlaps the cell. A query visits every overlapping box exactly once without
// any scratch memory: a box found in several covered cells is handled only in the cell holding
// the lower-left corner of (query box intersect obstacle box), which both cell ranges contain.

#include <algorithm>
#include <cmath>
#include <vector>

#include "framework/geometry/polygon.h"

namespace bboe {

class ObstacleGrid {
 public:
  ObstacleGrid() = default;
  // `bounds` must have positive width and height; boxes may reach outside it (they are
  // filed in the border cells).
  ObstacleGrid(const Aabb& bounds, std::vector<Aabb> boxes);

  int columns() const { return columns_; }
  int rows() const { return rows_; }

  // Calls visit(i) once for every box i overlapping `query` (closed boxes) until a call
  // returns true; returns whether one did.
  template <typename Visit>
  bool anyOf(const Aabb& query, Visit&& visit) const;

 private:
  struct Cell {
    int column;
    int row;
  };
  int columnOf(double x) const { return clampIndex((x - bounds_.min_x) * inverse_cell_width_, columns_); }
  int rowOf(double y) const { return clampIndex((y - bounds_.min_y) * inverse_cell_height_, rows_); }
  static int clampIndex(double scaled, int count) {
    // Written so NaN lands in cell 0 instead of an out-of-range index.
    if (!(scaled > 0.0)) return 0;
    if (scaled >= count) return count - 1;
    return static_cast<int>(scaled);
  }

  Aabb bounds_;
  int columns_ = 1;
  int rows_ = 1;
  double inverse_cell_width_ = 0.0;
  double inverse_cell_height_ = 0.0;
  std::vector<Aabb> boxes_;
  std::vector<Cell> lowest_cell_;  // per box: the lowest column and row it is filed in
  std::vector<int> cell_begin_;    // cell c lists cell_items_[cell_begin_[c], cell_begin_[c + 1])
  std::vector<int> cell_items_;
};

template <typename Visit>
bool ObstacleGrid::anyOf(const Aabb& query, Visit&& visit) const {
  const int column_begin = columnOf(query.min_x);
  const int column_end = columnOf(query.max_x);
  const int row_begin = rowOf(query.min_y);
  const int row_end = rowOf(query.max_y);
  for (int row = row_begin; row <= row_end; ++row) {
    for (int column = column_begin; column <= column_end; ++column) {
      const int cell = row * columns_ + column;
      for (int k = cell_begin_[cell]; k < cell_begin_[cell + 1]; ++k) {
        const int i = cell_items_[k];
        const Cell& lowest = lowest_cell_[i];
        if (column != std::max(column_begin, lowest.column) || row != std::max(row_begin, lowest.row)) continue;
        if (boxes_[i].overlaps(query) && visit(i)) return true;
      }
    }
  }
  return false;
}

}  // namespace bboe
