// CGAL's Minkowski sum, with exact constructions (the sum builds new points), converted back to
// doubles. The disc polygon's nanometre of slack (circle_polygon.h) covers that rounding.

#include "framework/world/obstacle_inflation.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/minkowski_sum_2.h>

#include "framework/geometry/circle_polygon.h"

namespace bboe {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<Kernel>;

CgalPolygon toCgal(const Polygon& polygon) {
  CgalPolygon out;
  for (const Point2& p : polygon.vertices) out.push_back(Kernel::Point_2(p.x, p.y));
  if (out.is_clockwise_oriented()) out.reverse_orientation();
  return out;
}

}  // namespace

Polygon inflateObstacle(const Polygon& obstacle, double margin) {
  if (margin <= 0.0) return obstacle;
  const CgalPolygon disc = toCgal(circumscribedPolygon(0.0, 0.0, margin, kObstacleCircleSides));
  const CGAL::Polygon_with_holes_2<Kernel> sum = CGAL::minkowski_sum_2(toCgal(obstacle), disc);
  Polygon out;
  for (auto v = sum.outer_boundary().vertices_begin(); v != sum.outer_boundary().vertices_end(); ++v) {
    out.vertices.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  }
  return out;
}

}  // namespace bboe
