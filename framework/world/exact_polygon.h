#pragma once
// Polygons in CGAL's exact-constructions kernel, for the operations that build new points
// (Boolean sets, Minkowski sums). Included only by the .cc files that need them: the header
// is heavy.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include "framework/geometry/polygon.h"

namespace bboe {

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPolygon = CGAL::Polygon_2<ExactKernel>;

// The same vertices in the same order (so the same orientation).
inline ExactPolygon toExact(const Polygon& polygon) {
  ExactPolygon exact;
  for (const Point2& p : polygon.vertices) exact.push_back({p.x, p.y});
  return exact;
}

}  // namespace bboe
