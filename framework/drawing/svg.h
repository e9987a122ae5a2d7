#pragma once
// A small SVG writer for worlds, robots, trees and paths. Coordinates are world metres with y
// up; the drawing maps them onto an SVG viewBox (whose y points down) over the given bounds.

#include <span>
#include <string>

#include "framework/geometry/polygon.h"
#include "framework/world/world.h"

namespace bboe {

struct SvgStyle {
  std::string stroke = "black";
  std::string fill = "none";
  double fill_opacity = 1.0;
  double stroke_width = 0.03;  // metres
  std::string css_class;       // lets later tools (and tests) pick elements out; empty: none
};

class SvgDrawing {
 public:
  // `bounds` is the drawn area; `pixels_per_metre` only sets the image's default size.
  explicit SvgDrawing(const Aabb& bounds, double pixels_per_metre = 40.0);

  // The bounds' outline and every obstacle, filled grey.
  void addWorld(const World& world);
  void addPolygon(const Polygon& polygon, const SvgStyle& style);
  // Every body, outlined in `colour` and lightly filled with it.
  void addFootprint(const Footprint& footprint, const std::string& colour);
  void addPolyline(std::span<const Point2> points, const std::string& colour, double width);
  void addCircle(const Point2& centre, double radius, const SvgStyle& style);
  void addPoint(const Point2& p, const std::string& colour, double radius = 0.1);
  // `size` is the font height in metres; the text starts at p.
  void addText(const Point2& p, const std::string& text, const std::string& colour = "black", double size = 0.4);

  std::string str() const;
  // Written atomically: readers never see half a drawing.
  void save(const std::string& path) const;

 private:
  std::string point(const Point2& p) const;  // "x,y" in viewBox units
  std::string x(double world_x) const;
  std::string y(double world_y) const;

  Aabb bounds_;
  double pixels_per_metre_;
  std::string body_;
};

}  // namespace bboe
