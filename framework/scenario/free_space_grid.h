#pragma once
// Whether a disc can travel between two points of a world: a breadth-first search over a grid
// whose cells are free only when the disc, centred anywhere within the cell, clears every
// obstacle and stays inside the bounds. It is conservative (it may miss passages narrower than
// the disc plus one cell diagonal), never optimistic. A disc holding the robot's footprint that
// can reach the goal also lets a robot that turns in place (the diff drive) reach it.

#include <vector>

#include "framework/geometry/polygon.h"
#include "framework/world/world.h"

namespace bboe {

class FreeSpaceGrid {
 public:
  FreeSpaceGrid(const Aabb& bounds, double disc_radius, double cell_size);

  // Blocks every cell from which the disc could touch the obstacle.
  void block(const Polygon& obstacle);
  // Blocks the obstacle only if a and b stay connected; returns whether it did.
  bool blockIfStillConnected(const Polygon& obstacle, const Point2& a, const Point2& b);

  bool isFree(const Point2& p) const;
  // A path of free cells (4-neighbour steps) joins the cells of a and b.
  bool connected(const Point2& a, const Point2& b) const;

 private:
  int columnOf(double x) const;  // clamped to the grid
  int rowOf(double y) const;
  int cellIndex(const Point2& p) const;
  Point2 cellCentre(int column, int row) const;
  // Calls visit(cell) for every cell the disc could touch the obstacle from, free or not.
  template <typename Visit>
  void forEachCellNear(const Polygon& obstacle, Visit&& visit);

  Aabb bounds_;
  double cell_size_;
  double clearance_;  // disc radius plus the largest offset of a point from its cell centre
  int columns_;
  int rows_;
  std::vector<char> free_;  // row-major
};

// Euclidean distance from p to the polygon's area (0 inside).
double distanceToPolygon(const Point2& p, const Polygon& polygon);

// The grid for a whole world, with the default resolution of the connectivity checks.
inline constexpr double kFreeSpaceCellSize = 0.05;
FreeSpaceGrid freeSpaceOf(const World& world, double disc_radius, double cell_size = kFreeSpaceCellSize);

}  // namespace bboe
