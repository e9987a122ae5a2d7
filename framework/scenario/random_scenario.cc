#include "framework/scenario/random_scenario.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "framework/core/input_error.h"
#include "framework/scenario/box_obstacle.h"
#include "framework/scenario/free_space_grid.h"
#include "systems/system_registry.h"

namespace bboe {

const std::vector<Difficulty>& difficulties() {
  static const std::vector<Difficulty> kAll = {
      {"easy", 0.05, 1.0, 2.5},
      {"medium", 0.15, 1.0, 3.0},
      {"hard", 0.25, 0.8, 3.0},
      {"very_hard", 0.35, 0.8, 3.0},
  };
  return kAll;
}

const Difficulty& difficultyByName(const std::string& name) {
  for (const Difficulty& d : difficulties()) {
    if (d.name == name) return d;
  }
  throw InputError("", "difficulty", fmt::format("unknown difficulty \"{}\" (easy, medium, hard, very_hard)", name));
}

namespace {

// Coverage may end this far below the target (the fill stops) or above it (a last obstacle).
constexpr double kCoverageShortfall = 0.005;
constexpr double kCoverageOvershoot = 0.01;
constexpr int kCandidatesPerLayout = 20000;
constexpr int kMaxLayouts = 100;
// Room around start and goal beyond the robot's disc, so it can leave in any direction.
constexpr double kStartGoalMargin = 0.5;

// Doubles derived from the 64-bit draws, so a seed gives the same world on every library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }

 private:
  std::mt19937_64 engine_;
};

double area(const Polygon& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon.vertices[i];
    const Point2& b = polygon.vertices[(i + 1) % n];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * std::abs(twice);
}

// Vertices on an ellipse at increasing angles always form a convex polygon; a box is the
// four-vertex case with the vertices at the ellipse's diagonal corners.
Polygon ellipsePolygon(Random& random, const Point2& centre, double half_x, double half_y, double rotation,
                       int vertex_count, bool evenly_spaced) {
  Polygon polygon;
  const double step = 2.0 * std::numbers::pi / vertex_count;
  const double phase = evenly_spaced ? 0.25 * std::numbers::pi : random.uniform(0.0, step);
  for (int k = 0; k < vertex_count; ++k) {
    const double jitter = evenly_spaced ? 0.0 : random.uniform(-0.3, 0.3) * step;
    const double angle = phase + k * step + jitter;
    const double ex = half_x * std::sqrt(2.0) * std::cos(angle);
    const double ey = half_y * std::sqrt(2.0) * std::sin(angle);
    polygon.vertices.push_back({centre.x + ex * std::cos(rotation) - ey * std::sin(rotation),
                                centre.y + ex * std::sin(rotation) + ey * std::cos(rotation)});
  }
  return polygon;
}

// Half axis-aligned boxes (dynobench's kind), a quarter rotated rectangles, a quarter convex
// polygons with 3-7 vertices.
Polygon randomObstacle(Random& random, const Difficulty& difficulty) {
  const Point2 centre{random.uniform(0.0, kRandomWorldSize), random.uniform(0.0, kRandomWorldSize)};
  const double half_x = 0.5 * random.uniform(difficulty.min_extent, difficulty.max_extent);
  const double half_y = 0.5 * random.uniform(difficulty.min_extent, difficulty.max_extent);
  const int kind = random.below(4);
  if (kind <= 1) return boxPolygon(centre.x, centre.y, 2.0 * half_x, 2.0 * half_y);
  const double rotation = random.uniform(0.0, std::numbers::pi);
  if (kind == 2) return ellipsePolygon(random, centre, half_x, half_y, rotation, 4, true);
  return ellipsePolygon(random, centre, half_x, half_y, rotation, 3 + random.below(5), false);
}

struct Endpoints {
  Pose start;
  Pose goal;
};

// Millimetres and milliradians keep the written files readable.
double roundToThousandths(double v) { return std::round(v * 1000.0) / 1000.0; }

Endpoints randomEndpoints(Random& random, double robot_radius) {
  const double margin = robot_radius + kStartGoalMargin;
  const auto sample = [&] {
    return Pose{roundToThousandths(random.uniform(margin, kRandomWorldSize - margin)),
                 roundToThousandths(random.uniform(margin, kRandomWorldSize - margin)),
                 roundToThousandths(random.uniform(-3.14159, 3.14159))};
  };
  while (true) {
    const Endpoints e{sample(), sample()};
    const double distance = std::hypot(e.goal.x - e.start.x, e.goal.y - e.start.y);
    if (distance >= kMinStartGoalDistance && distance <= kMaxStartGoalDistance) return e;
  }
}

// Adds obstacles until the coverage is reached, refusing any that overlaps another, leaves the
// world or cuts the start off from the goal. Empty when the fill stalls.
std::vector<Polygon> fillWorld(Random& random, const Difficulty& difficulty, const Aabb& bounds,
                               const Endpoints& ends, double robot_radius) {
  const Point2 start{ends.start.x, ends.start.y};
  const Point2 goal{ends.goal.x, ends.goal.y};
  const double world_area = (bounds.max_x - bounds.min_x) * (bounds.max_y - bounds.min_y);
  const double wanted = (difficulty.coverage - kCoverageShortfall) * world_area;
  const double allowed = (difficulty.coverage + kCoverageOvershoot) * world_area;

  const double start_goal_clearance = robot_radius + kStartGoalMargin;
  FreeSpaceGrid free_space(bounds, robot_radius, kFreeSpaceCellSize);
  std::vector<Polygon> obstacles;
  World placed(bounds, {});
  double covered = 0.0;
  for (int candidate = 0; candidate < kCandidatesPerLayout && covered < wanted; ++candidate) {
    Polygon obstacle = randomObstacle(random, difficulty);
    const double obstacle_area = area(obstacle);
    if (covered + obstacle_area > allowed || !placed.isValid(obstacle)) continue;
    if (distanceToPolygon(start, obstacle) <= start_goal_clearance) continue;
    if (distanceToPolygon(goal, obstacle) <= start_goal_clearance) continue;
    if (!free_space.blockIfStillConnected(obstacle, start, goal)) continue;
    obstacles.push_back(std::move(obstacle));
    covered += obstacle_area;
    placed = World(bounds, obstacles);
  }
  if (covered < wanted) obstacles.clear();
  return obstacles;
}

}  // namespace

Scenario generateRandomScenario(const std::string& difficulty_name, std::uint64_t seed, const SystemRegistry& systems,
                                const std::string& system_name) {
  const Difficulty& difficulty = difficultyByName(difficulty_name);
  if (systems.find(system_name) == nullptr) {
    throw InputError("", "system", fmt::format("unknown system \"{}\"", system_name));
  }
  std::shared_ptr<const System> system = systems.makeDefault(system_name);
  if (system->spatial()) {
    throw InputError("", "system", fmt::format("{} is spatial; random worlds are planar", system_name));
  }
  const Aabb bounds{0.0, 0.0, kRandomWorldSize, kRandomWorldSize};
  const double robot_radius = system->boundingRadius();
  Random random(seed);
  for (int layout = 0; layout < kMaxLayouts; ++layout) {
    const Endpoints ends = randomEndpoints(random, robot_radius);
    std::vector<Polygon> obstacles = fillWorld(random, difficulty, bounds, ends, robot_radius);
    if (obstacles.empty()) continue;
    // Every angle component takes the yaw: the robot (and its trailer) stands straight, at rest.
    const State rest = State::Zero(system->stateDim());
    State start = system->transform(rest, ends.start);
    State goal = system->transform(rest, ends.goal);
    return Scenario{fmt::format("random_{}_{}", difficulty.name, seed), "", std::move(system),
                    World(bounds, std::move(obstacles)), std::move(start), GoalRegion{std::move(goal)}};
  }
  throw std::runtime_error(fmt::format("no {} world could be filled for seed {}", difficulty.name, seed));
}

}  // namespace bboe
