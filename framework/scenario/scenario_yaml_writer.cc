// scenarioToYaml: rectangles that read back exactly as dynobench boxes are written as boxes, so
// files stay readable by dynobench when they need no polygon; everything else is a polygon.
// Numbers use the shortest text that reads back exactly, so a scenario round-trips bit for bit.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "framework/scenario/box_obstacle.h"
#include "framework/scenario/scenario.h"

namespace bboe {
namespace {

// Enough significant digits to write any double exactly.
constexpr int kMaxDigits = 17;

std::string numberText(double v) { return fmt::format("{}", v); }

void emitPair(YAML::Emitter& out, double a, double b) {
  out << YAML::Flow << YAML::BeginSeq << numberText(a) << numberText(b) << YAML::EndSeq;
}

void emitState(YAML::Emitter& out, const State& x) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < x.size(); ++i) out << numberText(x[i]);
  out << YAML::EndSeq;
}

void emitTriple(YAML::Emitter& out, double a, double b, double c) {
  out << YAML::Flow << YAML::BeginSeq << numberText(a) << numberText(b) << numberText(c) << YAML::EndSeq;
}

// A spatial world's bounds and cuboids, by their corners (exact as written).
void emitSpatialEnvironment(YAML::Emitter& out, const World& world) {
  const Box3& b = world.spatialBounds();
  out << YAML::Key << "min" << YAML::Value;
  emitTriple(out, b.min_x, b.min_y, b.min_z);
  out << YAML::Key << "max" << YAML::Value;
  emitTriple(out, b.max_x, b.max_y, b.max_z);
  if (world.obstacleMargin() > 0.0) out << YAML::Key << "obstacle_buffer" << YAML::Value << numberText(world.obstacleMargin());
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Box3& c : world.cuboids()) {
    out << YAML::BeginMap << YAML::Key << "type" << YAML::Value << "cuboid";
    out << YAML::Key << "min" << YAML::Value;
    emitTriple(out, c.min_x, c.min_y, c.min_z);
    out << YAML::Key << "max" << YAML::Value;
    emitTriple(out, c.max_x, c.max_y, c.max_z);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

bool sameVertices(const Polygon& a, const Polygon& b) {
  return std::equal(a.vertices.begin(), a.vertices.end(), b.vertices.begin(), b.vertices.end(),
                    [](const Point2& p, const Point2& q) { return p.x == q.x && p.y == q.y; });
}

double roundToDigits(double v, int significant_digits) {
  const std::string text = fmt::format("{:.{}g}", v, significant_digits);
  double rounded = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), rounded);
  return rounded;
}

struct BoxAxis {
  double center = 0.0;
  double size = 0.0;
};

// The shortest decimal centre and size whose box edges come out as exactly lo and hi. The plain
// midpoint and width often miss by a rounding (4.4 and 4.6 do not give back 4.5 and 0.2), while
// the file's own shorter decimals do.
std::optional<BoxAxis> exactBoxAxis(double lo, double hi) {
  for (int center_digits = 1; center_digits <= kMaxDigits; ++center_digits) {
    const double center = roundToDigits(0.5 * (lo + hi), center_digits);
    for (int size_digits = 1; size_digits <= kMaxDigits; ++size_digits) {
      const double size = roundToDigits(hi - lo, size_digits);
      const BoxAxis axis{center, size};
      const Polygon box = boxPolygon(axis.center, 0.0, axis.size, 1.0);
      if (box.vertices[0].x == lo && box.vertices[1].x == hi) return axis;
    }
  }
  return std::nullopt;
}

struct ExactBox {
  BoxAxis x;
  BoxAxis y;
};

// The obstacle as a dynobench box when one reads back as exactly its vertices.
std::optional<ExactBox> asExactBox(const Polygon& obstacle) {
  if (obstacle.vertices.size() != 4) return std::nullopt;
  const Aabb bounds = obstacle.boundingBox();
  const std::optional<BoxAxis> x = exactBoxAxis(bounds.min_x, bounds.max_x);
  const std::optional<BoxAxis> y = exactBoxAxis(bounds.min_y, bounds.max_y);
  if (!x || !y) return std::nullopt;
  const ExactBox box{*x, *y};
  if (!sameVertices(obstacle, boxPolygon(box.x.center, box.y.center, box.x.size, box.y.size))) return std::nullopt;
  return box;
}

void emitObstacle(YAML::Emitter& out, const Polygon& obstacle) {
  out << YAML::BeginMap;
  if (const std::optional<ExactBox> box = asExactBox(obstacle)) {
    out << YAML::Key << "type" << YAML::Value << "box";
    out << YAML::Key << "center" << YAML::Value;
    emitPair(out, box->x.center, box->y.center);
    out << YAML::Key << "size" << YAML::Value;
    emitPair(out, box->x.size, box->y.size);
  } else {
    out << YAML::Key << "type" << YAML::Value << "polygon";
    out << YAML::Key << "vertices" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Point2& p : obstacle.vertices) emitPair(out, p.x, p.y);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string scenarioToYaml(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << scenario.name;

  const Aabb& bounds = scenario.world.bounds();
  out << YAML::Key << "environment" << YAML::Value << YAML::BeginMap;
  if (scenario.world.spatial()) {
    emitSpatialEnvironment(out, scenario.world);
  } else {
    out << YAML::Key << "min" << YAML::Value;
    emitPair(out, bounds.min_x, bounds.min_y);
    out << YAML::Key << "max" << YAML::Value;
    emitPair(out, bounds.max_x, bounds.max_y);
    out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const Polygon& obstacle : scenario.world.obstacles()) emitObstacle(out, obstacle);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;

  out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << scenario.system->name();
  out << YAML::Key << "start" << YAML::Value;
  emitState(out, scenario.start);
  out << YAML::Key << "goal" << YAML::Value;
  emitState(out, scenario.goal.goal);
  out << YAML::EndMap << YAML::EndSeq;

  out << YAML::Key << "goal_tolerance" << YAML::Value << YAML::BeginMap;
  if (std::isfinite(scenario.goal.position_tolerance)) {
    out << YAML::Key << "position" << YAML::Value << numberText(scenario.goal.position_tolerance);
  }
  if (const GoalBall* ball = scenario.goal.ball.get()) {
    const char* key = ball->metric == GoalDistance::kDynobench ? "dynobench" : "distance";
    out << YAML::Key << key << YAML::Value << numberText(ball->radius);
  }
  if (scenario.goal.yaw_tolerance >= 0.0) {
    out << YAML::Key << "yaw" << YAML::Value << numberText(scenario.goal.yaw_tolerance);
  }
  if (!scenario.goal.components.empty()) {
    out << YAML::Key << "state" << YAML::Value << YAML::BeginMap;
    for (const ComponentTolerance& c : scenario.goal.components) out << YAML::Key << c.name << YAML::Value << numberText(c.tolerance);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace bboe
