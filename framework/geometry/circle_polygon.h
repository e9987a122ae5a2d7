#pragma once
// A disc as the regular polygon whose edges touch its circle (circumscribed). The polygon holds
// the whole disc, so a collision test against it can only report more contacts, never fewer:
// circular obstacles and circular robots are checked conservatively by the polygon tests.

#include <array>
#include <cmath>
#include <numbers>

#include "framework/geometry/polygon.h"

namespace bboe {

// Sides of the polygons standing for discs: obstacles (drawn and checked once per world) and
// robot bodies (checked at every step, so fewer). Their corners lie 0.5 % and 1.9 % beyond the radius.
inline constexpr int kObstacleCircleSides = 32;
inline constexpr int kBodyCircleSides = 16;

// The directions of a regular polygon's corners, counter-clockwise from angle 0, computed once
// per side count: robot discs are placed at every collision check.
template <int Sides>
const std::array<Point2, Sides>& unitCorners() {
  static const std::array<Point2, Sides> corners = [] {
    std::array<Point2, Sides> out{};
    for (int i = 0; i < Sides; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / Sides;
      out[static_cast<std::size_t>(i)] = {std::cos(angle), std::sin(angle)};
    }
    return out;
  }();
  return corners;
}

// The corners sit a nanometre further out than the exact circumscribed radius, so that their
// rounding to doubles cannot cut into the disc.
template <int Sides>
void placeCircumscribedPolygon(Polygon& out, double center_x, double center_y, double radius) {
  const double corner_radius = radius / std::cos(std::numbers::pi / Sides) + 1e-9;
  out.vertices.resize(static_cast<std::size_t>(Sides));
  const std::array<Point2, Sides>& unit = unitCorners<Sides>();
  for (std::size_t i = 0; i < unit.size(); ++i) {
    out.vertices[i] = {center_x + corner_radius * unit[i].x, center_y + corner_radius * unit[i].y};
  }
}

template <int Sides>
Polygon circumscribedPolygon(double center_x, double center_y, double radius) {
  Polygon polygon;
  placeCircumscribedPolygon<Sides>(polygon, center_x, center_y, radius);
  return polygon;
}

}  // namespace bboe
