#pragma once
// The planning world: rectangular bounds and simple-polygon obstacles, or (a spatial world) a
// box of bounds and axis-aligned cuboid obstacles, tested with CGAL's exact-predicates kernel
// behind this header (CGAL headers stay inside world.cc).

#include <memory>
#include <vector>

#include "framework/geometry/polygon.h"

namespace bboe {

class World {
 public:
  // Obstacles must be simple polygons (see isSimplePolygon); vertex order may be either way.
  World(Aabb bounds, std::vector<Polygon> obstacles);
  // A spatial world: planar footprints have no place in it, only spheres. `obstacle_margin`
  // grows every cuboid by a ball of that radius (the official worlds' obstacle buffer): a
  // sphere is tested against the cuboid with its radius grown by the margin, which is exactly
  // the test against the cuboid's Minkowski sum with the ball.
  static World ofCuboids(Box3 bounds, std::vector<Box3> cuboids, double obstacle_margin = 0.0);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // The (x, y) bounds; a spatial world's z bounds are in spatialBounds.
  const Aabb& bounds() const { return bounds_; }
  const std::vector<Polygon>& obstacles() const { return obstacles_; }
  bool spatial() const { return spatial_; }
  const Box3& spatialBounds() const { return spatial_bounds_; }
  const std::vector<Box3>& cuboids() const { return cuboids_; }
  double obstacleMargin() const { return obstacle_margin_; }

  // A new world of the same kind and geometry (World holds an index, so it is not copyable).
  World rebuilt() const;

  // A footprint is valid when every body lies inside the bounds (touching the boundary is
  // allowed) and no body touches or overlaps any obstacle (a shared point is a collision).
  bool isValid(const Footprint& footprint) const;
  bool isValid(const Polygon& body) const;
  // A sphere inside the spatial bounds (touching allowed) that neither touches nor overlaps a
  // grown cuboid. Never valid in a planar world.
  bool isValid(const Sphere& sphere) const;
  // The sphere inside a spatial world's bounds (touching allowed); obstacles not consulted.
  bool isInsideBounds(const Sphere& sphere) const;
  // A point inside the bounds and outside every obstacle (a point on an obstacle's boundary is
  // not free): the official code's test of its random targets.
  bool isFreePoint(const Point2& p) const;
  // The same for a spatial world: outside every grown cuboid.
  bool isFreeSpatialPoint(const Point3& p) const;

  // One end of a motion step: a footprint and, once boundSweepEnd accepted it, each body's box.
  struct SweepEnd {
    Footprint footprint;
    std::vector<Aabb> boxes;
  };
  // True when every body and sphere of the end's footprint is inside the bounds (touching
  // allowed); fills its boxes. A planar body is never inside a spatial world, nor a sphere in a
  // planar one.
  bool boundSweepEnd(SweepEnd& end) const;
  // The continuous test of one motion step between two ends that boundSweepEnd accepted (each
  // end is bounded once, and a motion's end is the next step's start): valid when the convex
  // hull of each body's two placements (the same body at both ends) is clear of every
  // obstacle, and each sphere's capsule between its two centres is covered by valid spheres. A
  // body that strays from its chords by at most d during the step sweeps only that hull grown
  // by d, so callers grow both ends' bodies by d first (System::sweepDeviation). Exact on the
  // given vertices up to the hull's rounding (world.cc).
  bool isValidSweep(const SweepEnd& from, const SweepEnd& to) const;

  // The area of the obstacles inside the bounds (overlaps counted once), for scenario stats.
  double obstacleArea() const;

 private:
  struct CuboidsTag {};
  World(CuboidsTag, Box3 bounds, std::vector<Box3> cuboids, double obstacle_margin);

  struct Impl;
  Aabb bounds_;
  std::vector<Polygon> obstacles_;
  bool spatial_ = false;
  Box3 spatial_bounds_;
  std::vector<Box3> cuboids_;
  double obstacle_margin_ = 0.0;
  std::unique_ptr<Impl> impl_;
};

// Exact (CGAL) test that a polygon is simple: at least 3 vertices, no self-intersection.
bool isSimplePolygon(const Polygon& polygon);

}  // namespace bboe
