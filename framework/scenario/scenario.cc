// Reading scenario files: dynobench's problem keys, polygon and circle obstacles, the official
// BBoE worlds' buffers, and goal_tolerance.

#include "framework/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/core/angles.h"
#include "framework/core/input_error.h"
#include "framework/core/text_file.h"
#include "framework/geometry/circle_polygon.h"
#include "framework/scenario/box_obstacle.h"
#include "framework/scenario/yaml_field.h"
#include "framework/world/obstacle_inflation.h"
#include "framework/world/state_validity_checker.h"
#include "systems/system_registry.h"

namespace bboe {

namespace {

// Every coordinate and length a world is built from stays within this (1000 km): CGAL's exact
// kernel and the grid broad phase overflow near the double range (a vertex at -1e308 crashed
// the obstacle-area overlay).
constexpr double kMaxCoordinate = 1e6;

double withinWorldRange(const YamlField& field, double value) {
  if (!(std::abs(value) <= kMaxCoordinate)) field.fail(fmt::format("{} is beyond +-{:g} m", value, kMaxCoordinate));
  return value;
}

std::vector<double> coordinates(const YamlField& field, std::size_t count) {
  std::vector<double> values = field.numbers(count);
  for (double v : values) withinWorldRange(field, v);
  return values;
}

// An optional non-negative margin (the official BBoE worlds' buffers); 0 when absent.
double readBuffer(const YamlField& environment, const std::string& key) {
  const std::optional<YamlField> field = environment.optional(key);
  if (!field) return 0.0;
  const double value = field->number();
  if (!(value >= 0.0)) field->fail("must not be negative");
  return withinWorldRange(*field, value);
}

// Refuses, at `max_field`, corners that do not rise on every axis.
void requireMaxAboveMin(const YamlField& max_field, const std::vector<double>& min, const std::vector<double>& max) {
  for (std::size_t axis = 0; axis < min.size(); ++axis) {
    if (!(min[axis] < max[axis])) max_field.fail("must exceed min on every axis");
  }
}

struct Corners {
  std::vector<double> min;
  std::vector<double> max;
};

// The bounds' corners on `axes` axes. The boundary buffer keeps the robot that far inside the
// walls: the bounds shrink by it on every axis.
Corners readCorners(const YamlField& environment, std::size_t axes) {
  Corners c{coordinates(environment["min"], axes), coordinates(environment["max"], axes)};
  requireMaxAboveMin(environment["max"], c.min, c.max);
  const double buffer = readBuffer(environment, "boundary_buffer");
  for (std::size_t axis = 0; axis < axes; ++axis) {
    if (!(c.min[axis] + buffer < c.max[axis] - buffer)) {
      environment["boundary_buffer"].fail(fmt::format("{} leaves no free space inside the bounds", buffer));
    }
    c.min[axis] += buffer;
    c.max[axis] -= buffer;
  }
  return c;
}

Aabb readBounds(const YamlField& environment) {
  const Corners c = readCorners(environment, 2);
  return {c.min[0], c.min[1], c.max[0], c.max[1]};
}

Polygon readCircle(const YamlField& obstacle) {
  const std::vector<double> center = coordinates(obstacle["center"], 2);
  const double radius = withinWorldRange(obstacle["radius"], obstacle["radius"].number());
  if (!(radius > 0.0)) obstacle["radius"].fail(fmt::format("{} must be positive", radius));
  return circumscribedPolygon<kObstacleCircleSides>(center[0], center[1], radius);
}

Polygon readBox(const YamlField& obstacle) {
  const std::vector<double> center = coordinates(obstacle["center"], 2);
  const std::vector<double> size = coordinates(obstacle["size"], 2);
  if (!(size[0] > 0.0 && size[1] > 0.0)) obstacle["size"].fail(fmt::format("{} must be positive", size));
  return boxPolygon(center[0], center[1], size[0], size[1]);
}

Polygon readPolygon(const YamlField& obstacle) {
  const YamlField vertices = obstacle["vertices"];
  Polygon polygon;
  for (const YamlField& vertex : vertices.elements()) {
    const std::vector<double> xy = coordinates(vertex, 2);
    polygon.vertices.push_back({xy[0], xy[1]});
  }
  if (!isSimplePolygon(polygon)) vertices.fail("not a simple polygon (at least 3 vertices, no self-intersection)");
  return polygon;
}

std::vector<Polygon> readObstacles(const YamlField& environment) {
  std::vector<Polygon> obstacles;
  const std::optional<YamlField> list = environment.optional("obstacles");
  if (!list) return obstacles;
  for (const YamlField& obstacle : list->elements()) {
    const YamlField type = obstacle["type"];
    const std::string kind = type.text();
    if (kind == "box") {
      obstacles.push_back(readBox(obstacle));
    } else if (kind == "polygon") {
      obstacles.push_back(readPolygon(obstacle));
    } else if (kind == "circle") {
      obstacles.push_back(readCircle(obstacle));
    } else {
      type.fail(fmt::format("unknown obstacle type \"{}\" (expected box, polygon or circle)", kind));
    }
  }
  // Every obstacle grows by the buffer, so the planners and the validator see one geometry.
  const double buffer = readBuffer(environment, "obstacle_buffer");
  for (Polygon& obstacle : obstacles) obstacle = inflateObstacle(obstacle, buffer);
  return obstacles;
}

// A spatial world: 3-D bounds (the boundary buffer shrinks them on every axis) and cuboid
// obstacles given by their corners, each grown by the obstacle buffer (World's margin: exactly
// the cuboid's Minkowski sum with a ball of that radius).
World readSpatialWorld(const YamlField& environment) {
  const Corners c = readCorners(environment, 3);
  const Box3 bounds{c.min[0], c.min[1], c.min[2], c.max[0], c.max[1], c.max[2]};
  const double margin = readBuffer(environment, "obstacle_buffer");
  std::vector<Box3> cuboids;
  if (const std::optional<YamlField> list = environment.optional("obstacles")) {
    for (const YamlField& obstacle : list->elements()) {
      const YamlField type = obstacle["type"];
      if (type.text() != "cuboid") type.fail(fmt::format("a 3-D environment holds cuboids only, got \"{}\"", type.text()));
      const std::vector<double> lo = coordinates(obstacle["min"], 3);
      const std::vector<double> hi = coordinates(obstacle["max"], 3);
      requireMaxAboveMin(obstacle["max"], lo, hi);
      cuboids.push_back({lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]});
    }
  }
  return World::ofCuboids(bounds, std::move(cuboids), margin);
}

// The environment as the robot needs it: planar for a planar system, 3-D for a spatial one.
World readWorld(const YamlField& environment, const System& system) {
  const std::size_t dims = environment["min"].elements().size();
  if (dims != (system.spatial() ? 3u : 2u)) {
    environment["min"].fail(fmt::format("{} is {}, so the environment needs {} coordinates, got {}", system.name(),
                                        system.spatial() ? "spatial" : "planar", system.spatial() ? 3 : 2, dims));
  }
  if (system.spatial()) return readSpatialWorld(environment);
  return World(readBounds(environment), readObstacles(environment));
}

std::shared_ptr<const System> readSystem(const YamlField& type, const SystemRegistry& systems) {
  const std::string name = type.text();
  if (systems.find(name) == nullptr) {
    std::vector<std::string> known;
    for (const SystemEntry& entry : systems.entries()) known.push_back(entry.name);
    type.fail(fmt::format("unknown system \"{}\" (known: {})", name, fmt::join(known, ", ")));
  }
  return systems.makeDefault(name);
}

// Explains why the checker refused x; the checker alone decides validity.
std::string invalidStateReason(const StateValidityChecker& checker, const State& x) {
  if (!checker.system().stateInBounds(x)) return "outside the system's state bounds";
  Footprint footprint;
  checker.system().footprint(x, footprint);
  for (const Sphere& s : footprint.spheres) {
    if (!checker.world().isInsideBounds(s)) return "the robot leaves the world bounds";
  }
  const Aabb& bounds = checker.world().bounds();
  for (const Polygon& body : footprint.bodies) {
    const Aabb box = body.boundingBox();
    if (box.min_x < bounds.min_x || box.min_y < bounds.min_y || box.max_x > bounds.max_x || box.max_y > bounds.max_y)
      return "the robot leaves the world bounds";
  }
  return "the robot collides with an obstacle";
}

State readState(const YamlField& field, const StateValidityChecker& checker) {
  const std::vector<double> values = field.numbers(static_cast<std::size_t>(checker.system().stateDim()));
  const State x = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  ValidityWorkspace workspace;
  if (!checker.isValid(x, workspace)) field.fail(fmt::format("{}: {}", values, invalidStateReason(checker, x)));
  return x;
}

// Per-component tolerances by the system's state names: `state: {v: 0.05, w: 0.05}`.
std::vector<ComponentTolerance> readComponentTolerances(const YamlField& field, const System& system) {
  const std::vector<std::string>& names = system.description().state_names;
  const std::vector<int>& angles = system.angleIndices();
  std::vector<ComponentTolerance> components;
  for (const auto& [key, value] : field.entries()) {
    const auto it = std::find(names.begin(), names.end(), key);
    if (it == names.end()) value.fail(fmt::format("unknown state component \"{}\" (known: {})", key, fmt::join(names, ", ")));
    const int index = static_cast<int>(it - names.begin());
    if (index < 3) value.fail(system.spatial() ? "x, y and z have their own key: position" : "x, y and yaw have their own keys: position and yaw");
    const double tolerance = value.number();
    if (!(tolerance >= 0.0)) value.fail("must not be negative");
    components.push_back({key, index, tolerance, std::find(angles.begin(), angles.end(), index) != angles.end()});
  }
  return components;
}

// A whole-state ball: `distance` in the system's distance, `dynobench` in dynobench's.
void readBall(const YamlField& tolerance, const char* key, GoalDistance metric, const std::shared_ptr<const System>& system,
              GoalRegion& region) {
  const std::optional<YamlField> field = tolerance.optional(key);
  if (!field) return;
  if (region.ball) field->fail("one whole-state ball only: give distance or dynobench, not both");
  const double radius = field->number();
  if (!(radius > 0.0)) field->fail("must be positive");
  region.ball = std::make_shared<const GoalBall>(GoalBall{metric, radius, system});
  // The ball alone decides, unless a position tolerance is given as well.
  region.position_tolerance = std::numeric_limits<double>::infinity();
}

// Without goal_tolerance, a problem naming its robot by dynobench's type gets dynobench's test.
GoalRegion readGoalTolerance(const YamlField& root, State goal, const std::shared_ptr<const System>& system,
                             bool dynobench_problem) {
  const std::optional<YamlField> tolerance = root.optional("goal_tolerance");
  if (!tolerance) return dynobench_problem ? dynobenchGoal(std::move(goal), system) : GoalRegion{std::move(goal)};
  for (const auto& [key, value] : tolerance->entries()) {
    if (key != "distance" && key != "dynobench" && key != "position" && key != "yaw" && key != "state") {
      value.fail("unknown key (expected position, yaw, state, distance or dynobench)");
    }
  }
  GoalRegion region{std::move(goal)};
  readBall(*tolerance, "distance", GoalDistance::kSystem, system, region);
  readBall(*tolerance, "dynobench", GoalDistance::kDynobench, system, region);
  if (const std::optional<YamlField> position = tolerance->optional("position")) {
    region.position_tolerance = position->number();
    if (!(region.position_tolerance > 0.0)) position->fail("must be positive");
  }
  if (const std::optional<YamlField> yaw = tolerance->optional("yaw")) {
    if (system->spatial()) yaw->fail(fmt::format("{} has no yaw", system->name()));
    region.yaw_tolerance = yaw->number();
    if (region.yaw_tolerance < 0.0) yaw->fail("must not be negative");
  }
  if (const std::optional<YamlField> state = tolerance->optional("state")) {
    region.components = readComponentTolerances(*state, *system);
  }
  return region;
}

}  // namespace

namespace {

Scenario parseScenarioNodes(const std::string& yaml_text, const std::string& source_name, const SystemRegistry& systems) {
  const YamlField root = YamlField::parseDocument(yaml_text, source_name);
  const std::optional<YamlField> name = root.optional("name");

  const YamlField robots = root["robots"];
  const std::vector<YamlField> robot_list = robots.elements();
  if (robot_list.size() != 1) robots.fail(fmt::format("expected exactly one robot, got {}", robot_list.size()));
  const YamlField& robot = robot_list.front();
  std::shared_ptr<const System> system = readSystem(robot["type"], systems);
  World world = readWorld(root["environment"], *system);

  const StateValidityChecker checker(*system, world);
  State start = readState(robot["start"], checker);
  State goal = readState(robot["goal"], checker);
  const bool dynobench_problem = systems.find(robot["type"].text())->name != robot["type"].text();  // a dynobench type
  GoalRegion goal_region = readGoalTolerance(root, std::move(goal), system, dynobench_problem);
  goal_region.placement = system->description().placement;

  const std::string scenario_name =
      name ? name->text() : std::filesystem::path(source_name).stem().string();
  return Scenario{scenario_name, "", std::move(system), std::move(world), std::move(start), std::move(goal_region)};
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& source_name, const SystemRegistry& systems) {
  return withYamlErrorsAsInputErrors(source_name, [&] { return parseScenarioNodes(yaml_text, source_name, systems); });
}

Scenario loadScenario(const std::string& path, const SystemRegistry& systems) {
  Scenario scenario = parseScenario(readTextFile(path, "scenario file"), path, systems);
  scenario.path = path;
  return scenario;
}

}  // namespace bboe
