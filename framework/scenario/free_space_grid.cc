#include "framework/scenario/free_space_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace bboe {
namespace {

double segmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length_squared = dx * dx + dy * dy;
  double t = length_squared > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length_squared : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Even-odd crossing test; points on the boundary are at distance 0 anyway.
bool inside(const Point2& p, const Polygon& polygon) {
  bool in = false;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = polygon.vertices[i];
    const Point2& b = polygon.vertices[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

double distanceToPolygon(const Point2& p, const Polygon& polygon) {
  if (inside(p, polygon)) return 0.0;
  double best = INFINITY;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best, segmentDistance(p, polygon.vertices[i], polygon.vertices[(i + 1) % n]));
  }
  return best;
}

FreeSpaceGrid::FreeSpaceGrid(const Aabb& bounds, double disc_radius, double cell_size)
    : bounds_(bounds),
      cell_size_(cell_size),
      clearance_(disc_radius + cell_size * std::sqrt(0.5)),
      columns_(static_cast<int>(std::ceil((bounds.max_x - bounds.min_x) / cell_size))),
      rows_(static_cast<int>(std::ceil((bounds.max_y - bounds.min_y) / cell_size))),
      free_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0) {
  for (int row = 0; row < rows_; ++row) {
    for (int column = 0; column < columns_; ++column) {
      const Point2 c = cellCentre(column, row);
      const bool inside_bounds = c.x - clearance_ >= bounds.min_x && c.x + clearance_ <= bounds.max_x &&
                                 c.y - clearance_ >= bounds.min_y && c.y + clearance_ <= bounds.max_y;
      free_[static_cast<std::size_t>(row * columns_ + column)] = inside_bounds ? 1 : 0;
    }
  }
}

Point2 FreeSpaceGrid::cellCentre(int column, int row) const {
  return {bounds_.min_x + (column + 0.5) * cell_size_, bounds_.min_y + (row + 0.5) * cell_size_};
}

int FreeSpaceGrid::columnOf(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - bounds_.min_x) / cell_size_)), 0, columns_ - 1);
}

int FreeSpaceGrid::rowOf(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - bounds_.min_y) / cell_size_)), 0, rows_ - 1);
}

int FreeSpaceGrid::cellIndex(const Point2& p) const { return rowOf(p.y) * columns_ + columnOf(p.x); }

template <typename Visit>
void FreeSpaceGrid::forEachCellNear(const Polygon& obstacle, Visit&& visit) {
  const Aabb box = obstacle.boundingBox();
  for (int row = rowOf(box.min_y - clearance_); row <= rowOf(box.max_y + clearance_); ++row) {
    for (int column = columnOf(box.min_x - clearance_); column <= columnOf(box.max_x + clearance_); ++column) {
      if (distanceToPolygon(cellCentre(column, row), obstacle) <= clearance_) {
        visit(free_[static_cast<std::size_t>(row * columns_ + column)]);
      }
    }
  }
}

void FreeSpaceGrid::block(const Polygon& obstacle) {
  forEachCellNear(obstacle, [](char& cell) { cell = 0; });
}

bool FreeSpaceGrid::blockIfStillConnected(const Polygon& obstacle, const Point2& a, const Point2& b) {
  std::vector<char*> newly_blocked;
  forEachCellNear(obstacle, [&](char& cell) {
    if (cell) newly_blocked.push_back(&cell);
    cell = 0;
  });
  if (connected(a, b)) return true;
  for (char* cell : newly_blocked) *cell = 1;
  return false;
}

bool FreeSpaceGrid::isFree(const Point2& p) const { return free_[static_cast<std::size_t>(cellIndex(p))] != 0; }

bool FreeSpaceGrid::connected(const Point2& a, const Point2& b) const {
  const int source = cellIndex(a);
  const int target = cellIndex(b);
  if (!free_[static_cast<std::size_t>(source)] || !free_[static_cast<std::size_t>(target)]) return false;
  std::vector<char> seen(free_.size(), 0);
  std::deque<int> frontier{source};
  seen[static_cast<std::size_t>(source)] = 1;
  while (!frontier.empty()) {
    const int cell = frontier.front();
    frontier.pop_front();
    if (cell == target) return true;
    const int column = cell % columns_;
    const int row = cell / columns_;
    const int neighbours[4][2] = {{column - 1, row}, {column + 1, row}, {column, row - 1}, {column, row + 1}};
    for (const auto& [c, r] : neighbours) {
      if (c < 0 || c >= columns_ || r < 0 || r >= rows_) continue;
      const std::size_t next = static_cast<std::size_t>(r * columns_ + c);
      if (free_[next] && !seen[next]) {
        seen[next] = 1;
        frontier.push_back(static_cast<int>(next));
      }
    }
  }
  return false;
}

FreeSpaceGrid freeSpaceOf(const World& world, double disc_radius, double cell_size) {
  FreeSpaceGrid grid(world.bounds(), disc_radius, cell_size);
  for (const Polygon& obstacle : world.obstacles()) grid.block(obstacle);
  return grid;
}

}  // namespace bboe
