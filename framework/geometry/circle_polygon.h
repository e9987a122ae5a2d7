#pragma once
// A disc as the regular polygon whose edges touch its circle (circumscribed). The polygon holds
// the whole disc, so a collision test against it can only report more contacts, never fewer:
// circular obstacles and circular robots are checked conservatively by the polygon tests.

#include <cmath>
#include <numbers>

#include "framework/geometry/polygon.h"

namespace bboe {

// Sides of the polygons standing for discs: obstacles (drawn and checked once per world) and
// robot bodies (checked at every step, so fewer). Their corners lie 0.5 % and 1.9 % beyond the radius.
inline constexpr int kObstacleCircleSides = 32;
inline constexpr int kBodyCircleSides = 16;

// Counter-clockwise from angle 0. The corners sit a nanometre further out than the exact
// circumscribed radius, so that their rounding to doubles cannot cut into the disc.
inline void placeCircumscribedPolygon(Polygon& out, double center_x, double center_y, double radius, int sides) {
  const double corner_radius = radius / std::cos(std::numbers::pi / sides) + 1e-9;
  out.vertices.resize(static_cast<std::size_t>(sides));
  for (int i = 0; i < sides; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / sides;
    out.vertices[static_cast<std::size_t>(i)] = {center_x + corner_radius * std::cos(angle),
                                                 center_y + corner_radius * std::sin(angle)};
  }
}

inline Polygon circumscribedPolygon(double center_x, double center_y, double radius, int sides) {
  Polygon polygon;
  placeCircumscribedPolygon(polygon, center_x, center_y, radius, sides);
  return polygon;
}

}  // namespace bboe
