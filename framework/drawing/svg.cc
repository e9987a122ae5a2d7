#include "framework/drawing/svg.h"

#include <fmt/format.h>

#include "framework/solution/solution.h"

namespace bboe {
namespace {

// Millimetres are plenty for a drawing and keep the file small.
std::string number(double v) { return fmt::format("{:.3f}", v); }

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string classAttribute(const std::string& css_class) {
  return css_class.empty() ? "" : " class=\"" + escapeXml(css_class) + "\"";
}

}  // namespace

SvgDrawing::SvgDrawing(const Aabb& bounds, double pixels_per_metre)
    : bounds_(bounds), pixels_per_metre_(pixels_per_metre) {}

std::string SvgDrawing::x(double world_x) const { return number(world_x - bounds_.min_x); }
std::string SvgDrawing::y(double world_y) const { return number(bounds_.max_y - world_y); }
std::string SvgDrawing::point(const Point2& p) const { return x(p.x) + "," + y(p.y); }

void SvgDrawing::addWorld(const World& world) {
  const Aabb& b = world.bounds();
  addPolygon(Polygon{{{b.min_x, b.min_y}, {b.max_x, b.min_y}, {b.max_x, b.max_y}, {b.min_x, b.max_y}}},
             SvgStyle{"black", "white", 1.0, 0.05, "bounds"});
  for (const Polygon& obstacle : world.obstacles()) {
    addPolygon(obstacle, SvgStyle{"#404040", "#808080", 1.0, 0.02, "obstacle"});
  }
  // A spatial world from above: each cuboid's shadow, translucent, so that stacked ones show.
  for (const Box3& c : world.cuboids()) {
    addPolygon(Polygon{{{c.min_x, c.min_y}, {c.max_x, c.min_y}, {c.max_x, c.max_y}, {c.min_x, c.max_y}}},
               SvgStyle{"#404040", "#808080", 0.35, 0.02, "obstacle"});
  }
}

void SvgDrawing::addPolygon(const Polygon& polygon, const SvgStyle& style) {
  std::string points;
  for (const Point2& p : polygon.vertices) points += (points.empty() ? "" : " ") + point(p);
  body_ += fmt::format("<polygon{} points=\"{}\" stroke=\"{}\" fill=\"{}\" fill-opacity=\"{}\" stroke-width=\"{}\"/>\n",
                       classAttribute(style.css_class), points, style.stroke, style.fill, number(style.fill_opacity),
                       number(style.stroke_width));
}

void SvgDrawing::addFootprint(const Footprint& footprint, const std::string& colour) {
  for (const Polygon& body : footprint.bodies) addPolygon(body, SvgStyle{colour, colour, 0.3, 0.02, "footprint"});
  for (const Sphere& s : footprint.spheres) addCircle({s.center.x, s.center.y}, s.radius, SvgStyle{colour, colour, 0.3, 0.02, "footprint"});
}

void SvgDrawing::addPolyline(std::span<const Point2> points, const std::string& colour, double width) {
  std::string coordinates;
  for (const Point2& p : points) coordinates += (coordinates.empty() ? "" : " ") + point(p);
  body_ += fmt::format("<polyline points=\"{}\" stroke=\"{}\" fill=\"none\" stroke-width=\"{}\"/>\n", coordinates,
                       colour, number(width));
}

void SvgDrawing::addCircle(const Point2& centre, double radius, const SvgStyle& style) {
  body_ += fmt::format(
      "<circle{} cx=\"{}\" cy=\"{}\" r=\"{}\" stroke=\"{}\" fill=\"{}\" fill-opacity=\"{}\" stroke-width=\"{}\"/>\n",
      classAttribute(style.css_class), x(centre.x), y(centre.y), number(radius), style.stroke, style.fill,
      number(style.fill_opacity), number(style.stroke_width));
}

void SvgDrawing::addPoint(const Point2& p, const std::string& colour, double radius) {
  addCircle(p, radius, SvgStyle{"none", colour, 1.0, 0.0, "point"});
}

void SvgDrawing::addText(const Point2& p, const std::string& text, const std::string& colour, double size) {
  body_ += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" font-family=\"sans-serif\" fill=\"{}\">{}</text>\n",
                       x(p.x), y(p.y), number(size), colour,
                       escapeXml(text));
}

std::string SvgDrawing::str() const {
  const double width = bounds_.max_x - bounds_.min_x;
  const double height = bounds_.max_y - bounds_.min_y;
  return fmt::format(
             "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">\n",
             number(width * pixels_per_metre_), number(height * pixels_per_metre_), number(width), number(height)) +
         body_ + "</svg>\n";
}

void SvgDrawing::save(const std::string& path) const { writeFileAtomically(path, str()); }

}  // namespace bboe
