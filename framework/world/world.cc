// World's validity queries. Only predicates are used (orientation, segment intersection,
// bounded side), so CGAL's Epick kernel answers them exactly on the double coordinates.

#include "framework/world/world.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Intersections_3/Iso_cuboid_3_Sphere_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "framework/core/input_error.h"
#include "framework/world/obstacle_grid.h"

namespace bboe {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using CgalSegment = Kernel::Segment_2;
using CgalCuboid = Kernel::Iso_cuboid_3;
using CgalSphere = Kernel::Sphere_3;

CgalPoint toCgal(const Point2& p) { return {p.x, p.y}; }

Aabb segmentBox(const CgalPoint& a, const CgalPoint& b) {
  return {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y())};
}

bool contains(const Aabb& outer, const Aabb& inner) {
  return outer.min_x <= inner.min_x && inner.max_x <= outer.max_x && outer.min_y <= inner.min_y &&
         inner.max_y <= outer.max_y;
}

// Closed containment; the comparisons are false for NaN coordinates, so those are outside.
bool insideBounds(const Point2& p, const Aabb& bounds) {
  return p.x >= bounds.min_x && p.x <= bounds.max_x && p.y >= bounds.min_y && p.y <= bounds.max_y;
}

// The body's box when every vertex is inside the bounds (the hot path of every step's check:
// one pass of min and max, then the box against the bounds); nullopt otherwise, or for a NaN
// vertex, which min and max would skip.
std::optional<Aabb> boxInsideBounds(const Polygon& body, const Aabb& bounds) {
  if (body.vertices.empty()) return std::nullopt;
  const Point2& first = body.vertices.front();
  Aabb box{first.x, first.y, first.x, first.y};
  bool nan = false;
  for (const Point2& p : body.vertices) {
    nan = nan || std::isnan(p.x) || std::isnan(p.y);
    box.min_x = p.x < box.min_x ? p.x : box.min_x;
    box.min_y = p.y < box.min_y ? p.y : box.min_y;
    box.max_x = p.x > box.max_x ? p.x : box.max_x;
    box.max_y = p.y > box.max_y ? p.y : box.max_y;
  }
  const bool inside = box.min_x >= bounds.min_x && box.max_x <= bounds.max_x && box.min_y >= bounds.min_y &&
                      box.max_y <= bounds.max_y;
  if (nan || !inside) return std::nullopt;
  return box;
}

// Closed containment in a convex polygon of either orientation: p is outside exactly when it is
// strictly left of one edge and strictly right of another (the edges' signed triangle areas
// with p sum to the polygon's signed area, so an outside point always sees both signs).
bool insideConvex(const Polygon& body, const CgalPoint& p) {
  bool left = false;
  bool right = false;
  const std::size_t n = body.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const CGAL::Orientation o = CGAL::orientation(toCgal(body.vertices[i]), toCgal(body.vertices[(i + 1) % n]), p);
    left = left || o == CGAL::LEFT_TURN;
    right = right || o == CGAL::RIGHT_TURN;
  }
  return !(left && right);
}

}  // namespace

namespace world_internal {
// An obstacle in the form the exact test wants: CGAL points plus per-edge boxes, so edges far
// from the body skip the segment predicate.
struct ObstacleShape {
  std::vector<CgalPoint> vertices;
  std::vector<Aabb> edge_boxes;  // edge i runs from vertex i to vertex i + 1 (cyclically)
  Aabb box;
};
}  // namespace world_internal
using world_internal::ObstacleShape;

struct World::Impl {
  std::vector<ObstacleShape> shapes;
  std::vector<CgalCuboid> cuboids;
  ObstacleGrid grid;  // over the polygons' boxes, or the cuboids' (x, y) shadows
};

namespace {

ObstacleShape makeShape(const Polygon& polygon) {
  ObstacleShape shape;
  for (const Point2& p : polygon.vertices) shape.vertices.push_back(toCgal(p));
  const std::size_t n = shape.vertices.size();
  for (std::size_t i = 0; i < n; ++i) shape.edge_boxes.push_back(segmentBox(shape.vertices[i], shape.vertices[(i + 1) % n]));
  shape.box = polygon.boundingBox();
  return shape;
}

// True when the convex body and the obstacle share at least one point. Either some boundary
// edges intersect (touching included), or one polygon lies wholly inside the other.
bool touchesOrOverlaps(const Polygon& body, const Aabb& body_box, const ObstacleShape& obstacle) {
  const std::size_t body_n = body.vertices.size();
  const std::size_t obstacle_n = obstacle.vertices.size();
  for (std::size_t j = 0; j < obstacle_n; ++j) {
    if (!obstacle.edge_boxes[j].overlaps(body_box)) continue;
    const CgalSegment edge(obstacle.vertices[j], obstacle.vertices[(j + 1) % obstacle_n]);
    for (std::size_t i = 0; i < body_n; ++i) {
      const CgalPoint a = toCgal(body.vertices[i]);
      const CgalPoint b = toCgal(body.vertices[(i + 1) % body_n]);
      // Disjoint boxes settle most pairs without the (rounding-mode switching) predicate.
      if (segmentBox(a, b).overlaps(obstacle.edge_boxes[j]) && CGAL::do_intersect(CgalSegment(a, b), edge)) return true;
    }
  }
  // No boundary contact: each polygon is wholly inside or wholly outside the other, so one
  // vertex decides; the box tests skip the cases that cannot be containment.
  if (contains(obstacle.box, body_box) &&
      CGAL::bounded_side_2(obstacle.vertices.begin(), obstacle.vertices.end(), toCgal(body.vertices.front()),
                           Kernel()) != CGAL::ON_UNBOUNDED_SIDE) {
    return true;
  }
  return contains(body_box, obstacle.box) && insideConvex(body, obstacle.vertices.front());
}

bool validBounds(const Aabb& b) {
  return std::isfinite(b.min_x) && std::isfinite(b.min_y) && std::isfinite(b.max_x) && std::isfinite(b.max_y) &&
         b.min_x < b.max_x && b.min_y < b.max_y;
}

Aabb planOf(const Box3& b) { return {b.min_x, b.min_y, b.max_x, b.max_y}; }

bool validBox(const Box3& b, bool positive_volume) {
  const bool finite = std::isfinite(b.min_x) && std::isfinite(b.min_y) && std::isfinite(b.min_z) && std::isfinite(b.max_x) &&
                      std::isfinite(b.max_y) && std::isfinite(b.max_z);
  if (!finite) return false;
  if (positive_volume) return b.min_x < b.max_x && b.min_y < b.max_y && b.min_z < b.max_z;
  return b.min_x <= b.max_x && b.min_y <= b.max_y && b.min_z <= b.max_z;
}

// The double just above r * r, so that the exact test's sphere never shrinks by rounding.
double squaredRadiusRoundedUp(double r) { return std::nextafter(r * r, std::numeric_limits<double>::infinity()); }

}  // namespace

World::World(Aabb bounds, std::vector<Polygon> obstacles)
    : bounds_(bounds), obstacles_(std::move(obstacles)), impl_(std::make_unique<Impl>()) {
  if (!validBounds(bounds_)) throw InputError("", "bounds", "must be finite with min < max on both axes");
  std::vector<Aabb> boxes;
  boxes.reserve(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    Polygon& obstacle = obstacles_[i];
    if (!isSimplePolygon(obstacle))
      throw InputError("", "obstacles[" + std::to_string(i) + "]", "not a simple polygon");
    std::vector<CgalPoint> points;
    for (const Point2& p : obstacle.vertices) points.push_back(toCgal(p));
    if (CGAL::orientation_2(points.begin(), points.end(), Kernel()) == CGAL::CLOCKWISE)
      std::reverse(obstacle.vertices.begin(), obstacle.vertices.end());
    impl_->shapes.push_back(makeShape(obstacle));
    boxes.push_back(impl_->shapes.back().box);
  }
  impl_->grid = ObstacleGrid(bounds_, std::move(boxes));
}

World World::ofCuboids(Box3 bounds, std::vector<Box3> cuboids, double obstacle_margin) {
  return World(CuboidsTag{}, bounds, std::move(cuboids), obstacle_margin);
}

World::World(CuboidsTag, Box3 bounds, std::vector<Box3> cuboids, double obstacle_margin)
    : bounds_(planOf(bounds)), spatial_(true), spatial_bounds_(bounds), cuboids_(std::move(cuboids)),
      obstacle_margin_(obstacle_margin), impl_(std::make_unique<Impl>()) {
  if (!validBox(bounds, true)) throw InputError("", "bounds", "must be finite with min < max on all three axes");
  if (!(obstacle_margin >= 0.0 && std::isfinite(obstacle_margin))) throw InputError("", "obstacle_buffer", "must be finite and not negative");
  std::vector<Aabb> boxes;
  boxes.reserve(cuboids_.size());
  for (std::size_t i = 0; i < cuboids_.size(); ++i) {
    const Box3& c = cuboids_[i];
    if (!validBox(c, false)) throw InputError("", "obstacles[" + std::to_string(i) + "]", "needs finite corners with min <= max");
    impl_->cuboids.emplace_back(c.min_x, c.min_y, c.min_z, c.max_x, c.max_y, c.max_z);
    boxes.push_back(planOf(c));
  }
  impl_->grid = ObstacleGrid(bounds_, std::move(boxes));
}

World World::rebuilt() const {
  if (spatial_) return ofCuboids(spatial_bounds_, cuboids_, obstacle_margin_);
  return World(bounds_, obstacles_);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

bool World::isValid(const Footprint& footprint) const {
  return std::all_of(footprint.bodies.begin(), footprint.bodies.end(), [&](const Polygon& body) { return isValid(body); }) &&
         std::all_of(footprint.spheres.begin(), footprint.spheres.end(), [&](const Sphere& s) { return isValid(s); });
}

bool World::isValid(const Polygon& body) const {
  if (spatial_) return false;
  const std::optional<Aabb> inside = boxInsideBounds(body, bounds_);
  if (!inside) return false;
  const Aabb& body_box = *inside;
  const bool collides = impl_->grid.anyOf(
      body_box, [&](int i) { return touchesOrOverlaps(body, body_box, impl_->shapes[static_cast<std::size_t>(i)]); });
  return !collides;
}

namespace {

// A capsule of half-length at most this share of its radius is covered by spheres of radius
// r + ell / (2k) at k evenly spaced centres, which overstates it by at most 5 % of r.
constexpr double kCapsuleOverstatement = 0.05;
constexpr int kMaxCapsuleSpheres = 64;

Aabb unionBox(const Aabb& a, const Aabb& b) {
  return {std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x), std::max(a.max_y, b.max_y)};
}

bool lexicographicallyLess(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// In doubles, not CGAL's filtered predicate, which costs more than the rest of a step's check:
// a nearly collinear vertex that rounding drops lies within ~1e-13 m of the hull's edge, far
// inside the 1e-5 m slack every sweep is grown by (System::rigidBodyDeviation).
bool leftTurn(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;
}

// The convex hull of two convex bodies, counter-clockwise, written into `hull`: Andrew's
// monotone chain, so the hull's vertices are input vertices. Not CGAL::convex_hull_2: it
// allocates on every call, and planners build a hull for every step near an obstacle; these
// buffers keep their capacity per thread.
void convexHull(const Polygon& a, const Polygon& b, Polygon& hull) {
  thread_local std::vector<Point2> points;
  thread_local std::vector<Point2> chain;
  points.assign(a.vertices.begin(), a.vertices.end());
  points.insert(points.end(), b.vertices.begin(), b.vertices.end());
  std::sort(points.begin(), points.end(), lexicographicallyLess);
  const std::size_t n = points.size();
  chain.resize(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && !leftTurn(chain[k - 2], chain[k - 1], points[i])) --k;
    chain[k++] = points[i];
  }
  for (std::size_t i = n - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && !leftTurn(chain[k - 2], chain[k - 1], points[i])) --k;
    chain[k++] = points[i];
  }
  hull.vertices.assign(chain.begin(), chain.begin() + static_cast<long>(k - 1));  // the last repeats the first
}

}  // namespace

bool World::boundSweepEnd(SweepEnd& end) const {
  const Footprint& f = end.footprint;
  end.boxes.clear();
  if (spatial_ ? !f.bodies.empty() : !f.spheres.empty()) return false;
  for (const Polygon& body : f.bodies) {
    const std::optional<Aabb> box = boxInsideBounds(body, bounds_);
    if (!box) return false;
    end.boxes.push_back(*box);
  }
  return std::all_of(f.spheres.begin(), f.spheres.end(), [&](const Sphere& s) { return isInsideBounds(s); });
}

bool World::isValidSweep(const SweepEnd& from, const SweepEnd& to) const {
  const Footprint& f = from.footprint;
  const Footprint& t = to.footprint;
  if (f.bodies.size() != t.bodies.size() || f.spheres.size() != t.spheres.size()) return false;
  thread_local Polygon hull;  // keeps its capacity: no allocation per step
  for (std::size_t i = 0; i < f.bodies.size(); ++i) {
    // The hull lies inside the union's box, so no candidate obstacle there settles the step
    // without building it (the common case away from obstacles).
    const Aabb box = unionBox(from.boxes[i], to.boxes[i]);
    bool built = false;
    const bool collides = impl_->grid.anyOf(box, [&](int k) {
      if (!built) {
        convexHull(f.bodies[i], t.bodies[i], hull);
        built = true;
      }
      return touchesOrOverlaps(hull, box, impl_->shapes[static_cast<std::size_t>(k)]);
    });
    if (collides) return false;
  }
  for (std::size_t i = 0; i < f.spheres.size(); ++i) {
    const Sphere& a = f.spheres[i];
    const Sphere& b = t.spheres[i];
    const Point3 d{b.center.x - a.center.x, b.center.y - a.center.y, b.center.z - a.center.z};
    const double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    const double radius = std::max(a.radius, b.radius);
    // Clamped as a double: the ratio may be infinite or NaN before the cast.
    const double wanted = std::ceil(length / (2.0 * kCapsuleOverstatement * radius));
    const int count = wanted >= 1.0 ? static_cast<int>(std::min(wanted, double{kMaxCapsuleSpheres})) : 1;
    // Every capsule point is within the radius of a segment point, which is within
    // length / (2 count) of a centre; rounded up so that the cover never shrinks.
    const double cover = std::nextafter(radius + length / (2.0 * count) + 1e-12, std::numeric_limits<double>::infinity());
    for (int k = 0; k < count; ++k) {
      const double share = (k + 0.5) / count;
      const Sphere s{{a.center.x + share * d.x, a.center.y + share * d.y, a.center.z + share * d.z}, cover};
      if (!isValid(s)) return false;
    }
  }
  return true;
}

bool World::isInsideBounds(const Sphere& sphere) const {
  const Point3& c = sphere.center;
  const double r = sphere.radius;
  const Box3& b = spatial_bounds_;
  // Written so that NaN fails every comparison. Exact up to the rounding of c +- r (an ulp of the
  // coordinates), as the planar test is exact on footprint vertices that were rounded.
  return spatial_ && c.x - r >= b.min_x && c.x + r <= b.max_x && c.y - r >= b.min_y && c.y + r <= b.max_y &&
         c.z - r >= b.min_z && c.z + r <= b.max_z;
}

bool World::isValid(const Sphere& sphere) const {
  if (!isInsideBounds(sphere)) return false;
  const Point3& c = sphere.center;
  const double r = sphere.radius;
  // Rounded up twice (the sum, then its square), so that the sphere tested is never smaller.
  const double reach = std::nextafter(r + obstacle_margin_, std::numeric_limits<double>::infinity());
  const CgalSphere cgal_sphere({c.x, c.y, c.z}, squaredRadiusRoundedUp(reach));
  const Aabb shadow{c.x - reach, c.y - reach, c.x + reach, c.y + reach};
  return !impl_->grid.anyOf(shadow, [&](int i) {
    const Box3& box = cuboids_[static_cast<std::size_t>(i)];
    if (c.z + reach < box.min_z || c.z - reach > box.max_z) return false;
    return CGAL::do_intersect(cgal_sphere, impl_->cuboids[static_cast<std::size_t>(i)]);
  });
}

bool World::isFreeSpatialPoint(const Point3& p) const {
  return isValid(Sphere{p, 0.0});
}

bool World::isFreePoint(const Point2& p) const {
  if (spatial_) return false;
  if (!insideBounds(p, bounds_)) return false;
  const Aabb point_box{p.x, p.y, p.x, p.y};
  return !impl_->grid.anyOf(point_box, [&](int i) {
    const ObstacleShape& shape = impl_->shapes[static_cast<std::size_t>(i)];
    return CGAL::bounded_side_2(shape.vertices.begin(), shape.vertices.end(), toCgal(p), Kernel()) != CGAL::ON_UNBOUNDED_SIDE;
  });
}

bool isSimplePolygon(const Polygon& polygon) {
  if (polygon.vertices.size() < 3) return false;
  std::vector<CgalPoint> points;
  points.reserve(polygon.vertices.size());
  for (const Point2& p : polygon.vertices) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    points.push_back(toCgal(p));
  }
  // What Polygon_2::is_simple runs, minus the polygon copy (and a GCC false-positive warning
  // about its temporary traits object).
  const Kernel kernel;
  return CGAL::is_simple_2(points.begin(), points.end(), kernel);
}

}  // namespace bboe
