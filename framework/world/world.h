#pragma once
// The planning world: rectangular bounds and simple-polygon obstacles, tested with CGAL's
// exact-predicates kernel behind this header (CGAL headers stay inside world.cc).

#include <memory>
#include <vector>

#include "framework/geometry/polygon.h"

namespace bboe {

class World {
 public:
  // Obstacles must be simple polygons (see isSimplePolygon); vertex order may be either way.
  World(Aabb bounds, std::vector<Polygon> obstacles);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const Aabb& bounds() const { return bounds_; }
  const std::vector<Polygon>& obstacles() const { return obstacles_; }

  // A footprint is valid when every body lies inside the bounds (touching the boundary is
  // allowed) and no body touches or overlaps any obstacle (a shared point is a collision).
  bool isValid(const Footprint& footprint) const;
  bool isValid(const Polygon& body) const;
  // A point inside the bounds and outside every obstacle (a point on an obstacle's boundary is
  // not free): the official code's test of its random targets.
  bool isFreePoint(const Point2& p) const;

  // The area of the obstacles inside the bounds (overlaps counted once), for scenario stats.
  double obstacleArea() const;

 private:
  struct Impl;
  Aabb bounds_;
  std::vector<Polygon> obstacles_;
  std::unique_ptr<Impl> impl_;
};

// Exact (CGAL) test that a polygon is simple: at least 3 vertices, no self-intersection.
bool isSimplePolygon(const Polygon& polygon);

}  // namespace bboe
