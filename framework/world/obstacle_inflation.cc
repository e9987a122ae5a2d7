// CGAL's Minkowski sum, with exact constructions (the sum builds new points), converted back to
// doubles. The disc polygon's nanometre of slack (circle_polygon.h) covers that rounding.

#include "framework/world/obstacle_inflation.h"

#include <CGAL/minkowski_sum_2.h>

#include "framework/geometry/circle_polygon.h"
#include "framework/world/exact_polygon.h"

namespace bboe {
namespace {

ExactPolygon counterClockwise(const Polygon& polygon) {
  ExactPolygon out = toExact(polygon);
  if (out.is_clockwise_oriented()) out.reverse_orientation();
  return out;
}

}  // namespace

Polygon inflateObstacle(const Polygon& obstacle, double margin) {
  if (margin <= 0.0) return obstacle;
  const ExactPolygon disc = counterClockwise(circumscribedPolygon<kObstacleCircleSides>(0.0, 0.0, margin));
  const CGAL::Polygon_with_holes_2<ExactKernel> sum = CGAL::minkowski_sum_2(counterClockwise(obstacle), disc);
  Polygon out;
  for (auto v = sum.outer_boundary().vertices_begin(); v != sum.outer_boundary().vertices_end(); ++v) {
    out.vertices.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  }
  return out;
}

}  // namespace bboe
