// World::obstacleArea lives apart from world.cc: Boolean set operations need an
// exact-constructions kernel (intersection points are new coordinates) and a heavy header.

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

#include <iterator>

#include "framework/world/exact_polygon.h"
#include "framework/world/world.h"

namespace bboe {

double World::obstacleArea() const {
  if (obstacles_.empty()) return 0.0;
  std::vector<ExactPolygon> polygons;  // counter-clockwise: the constructor normalised them
  polygons.reserve(obstacles_.size());
  for (const Polygon& obstacle : obstacles_) polygons.push_back(toExact(obstacle));
  CGAL::Polygon_set_2<ExactKernel> covered;
  covered.join(polygons.begin(), polygons.end());
  covered.intersection(toExact(Polygon{{{bounds_.min_x, bounds_.min_y},
                                        {bounds_.max_x, bounds_.min_y},
                                        {bounds_.max_x, bounds_.max_y},
                                        {bounds_.min_x, bounds_.max_y}}}));
  std::vector<CGAL::Polygon_with_holes_2<ExactKernel>> parts;
  covered.polygons_with_holes(std::back_inserter(parts));
  ExactKernel::FT area = 0;
  for (const auto& part : parts) {
    area += CGAL::abs(part.outer_boundary().area());
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) area -= CGAL::abs(hole->area());
  }
  return CGAL::to_double(area);
}

}  // namespace bboe
