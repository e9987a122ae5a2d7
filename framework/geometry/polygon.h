#pragma once
// Plain polygon values. Exact predicates (CGAL) live behind framework/world/.

#include <algorithm>
#include <vector>

#include "framework/geometry/spatial.h"

namespace bboe {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// Axis-aligned box, used for world bounds and the collision broad phase.
struct Aabb {
  double min_x = 0.0;
  double min_y = 0.0;
  double max_x = 0.0;
  double max_y = 0.0;

  bool overlaps(const Aabb& o) const {
    return min_x <= o.max_x && o.min_x <= max_x && min_y <= o.max_y && o.min_y <= max_y;
  }
};

// A simple polygon, vertices in counter-clockwise order.
struct Polygon {
  std::vector<Point2> vertices;

  Aabb boundingBox() const {
    Aabb box{vertices.front().x, vertices.front().y, vertices.front().x, vertices.front().y};
    for (const Point2& p : vertices) {
      box.min_x = std::min(box.min_x, p.x);
      box.min_y = std::min(box.min_y, p.y);
      box.max_x = std::max(box.max_x, p.x);
      box.max_y = std::max(box.max_y, p.y);
    }
    return box;
  }
};

// A robot's footprint placed at one state: one convex polygon per rigid body of a planar
// system, or the spheres of a spatial one.
struct Footprint {
  std::vector<Polygon> bodies;
  std::vector<Sphere> spheres;
};

}  // namespace bboe
