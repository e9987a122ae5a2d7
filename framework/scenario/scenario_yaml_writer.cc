// scenarioToYaml: rectangles that read back exactly as dynobench boxes are written as boxes, so
// files stay readable by dynobench when they need no polygon; everything else is a polygon.
// Numbers use the shortest text that reads back exactly, so a scenario round-trips bit for bit.

#include <algorithm>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "framework/scenario/box_obstacle.h"
#include "framework/scenario/scenario.h"

namespace bboe {
namespace {

std::string numberText(double v) { return fmt::format("{}", v); }

void emitPair(YAML::Emitter& out, double a, double b) {
  out << YAML::Flow << YAML::BeginSeq << numberText(a) << numberText(b) << YAML::EndSeq;
}

void emitState(YAML::Emitter& out, const State& x) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < x.size(); ++i) out << numberText(x[i]);
  out << YAML::EndSeq;
}

bool sameVertices(const Polygon& a, const Polygon& b) {
  return std::equal(a.vertices.begin(), a.vertices.end(), b.vertices.begin(), b.vertices.end(),
                    [](const Point2& p, const Point2& q) { return p.x == q.x && p.y == q.y; });
}

void emitObstacle(YAML::Emitter& out, const Polygon& obstacle) {
  const Aabb box = obstacle.boundingBox();
  const double center_x = 0.5 * (box.min_x + box.max_x);
  const double center_y = 0.5 * (box.min_y + box.max_y);
  const double size_x = box.max_x - box.min_x;
  const double size_y = box.max_y - box.min_y;
  out << YAML::BeginMap;
  if (sameVertices(obstacle, boxPolygon(center_x, center_y, size_x, size_y))) {
    out << YAML::Key << "type" << YAML::Value << "box";
    out << YAML::Key << "center" << YAML::Value;
    emitPair(out, center_x, center_y);
    out << YAML::Key << "size" << YAML::Value;
    emitPair(out, size_x, size_y);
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
  out << YAML::Key << "min" << YAML::Value;
  emitPair(out, bounds.min_x, bounds.min_y);
  out << YAML::Key << "max" << YAML::Value;
  emitPair(out, bounds.max_x, bounds.max_y);
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Polygon& obstacle : scenario.world.obstacles()) emitObstacle(out, obstacle);
  out << YAML::EndSeq << YAML::EndMap;

  out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << scenario.system->name();
  out << YAML::Key << "start" << YAML::Value;
  emitState(out, scenario.start);
  out << YAML::Key << "goal" << YAML::Value;
  emitState(out, scenario.goal.goal);
  out << YAML::EndMap << YAML::EndSeq;

  out << YAML::Key << "goal_tolerance" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value << numberText(scenario.goal.position_tolerance);
  if (scenario.goal.yaw_tolerance >= 0.0) {
    out << YAML::Key << "yaw" << YAML::Value << numberText(scenario.goal.yaw_tolerance);
  }
  out << YAML::EndMap;

  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace bboe
