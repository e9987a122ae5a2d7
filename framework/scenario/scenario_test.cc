#include "framework/scenario/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "framework/core/input_error.h"
#include "framework/scenario/free_space_grid.h"
#include "framework/scenario/random_scenario.h"
#include "framework/scenario/scenario_test_support.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const std::string kSource = BBOE_SOURCE_DIR;

std::string shipped(const std::string& name) { return kSource + "/experiments/scenarios/" + name + ".yaml"; }

double coverage(const World& world) {
  const Aabb& b = world.bounds();
  return world.obstacleArea() / ((b.max_x - b.min_x) * (b.max_y - b.min_y));
}

bool startConnectedToGoal(const Scenario& s) {
  return freeSpaceOf(s.world, s.system->boundingRadius())
      .connected({s.start[0], s.start[1]}, {s.goal.goal[0], s.goal.goal[1]});
}

TEST(ShippedScenarios, DiffDriveBenchmarksMatchTheirDifficulty) {
  for (const Difficulty& difficulty : difficulties()) {
    SCOPED_TRACE(difficulty.name);
    const Scenario s = loadScenario(shipped(difficulty.name), systemRegistry());
    EXPECT_EQ(s.name, difficulty.name);
    EXPECT_EQ(s.system->name(), "diff_drive");
    EXPECT_NEAR(coverage(s.world), difficulty.coverage, 0.03);
    const double distance = s.system->positionDistance(s.start, s.goal.goal);
    EXPECT_GE(distance, kMinStartGoalDistance);
    EXPECT_LE(distance, kMaxStartGoalDistance);
    EXPECT_TRUE(startConnectedToGoal(s));
  }
}

TEST(ShippedScenarios, UnicycleAndCarWithTrailerAreSolvableForTheirDisc) {
  for (const std::string name : {"unicycle", "car_with_trailer"}) {
    SCOPED_TRACE(name);
    const Scenario s = loadScenario(shipped(name), systemRegistry());
    EXPECT_EQ(s.system->name(), name);
    EXPECT_GT(coverage(s.world), 0.05);
    EXPECT_TRUE(startConnectedToGoal(s));
  }
}

TEST(ShippedScenarios, UnicycleStartsAndEndsAtRest) {
  const Scenario s = loadScenario(shipped("unicycle"), systemRegistry());
  ASSERT_EQ(s.start.size(), 5);
  EXPECT_EQ(s.start.tail(2).norm(), 0.0);
  EXPECT_EQ(s.goal.goal.tail(2).norm(), 0.0);
}

TEST(Dynobench, EveryProblemFileParses) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(kSource + "/tests/data/dynobench/envs")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = loadScenario(entry.path().string(), systemRegistry());
    // The folder names dynobench's system: our model under that name, integrated as dynobench does.
    EXPECT_EQ(entry.path().parent_path().filename().string(), s.system->name());
    EXPECT_FALSE(s.world.obstacles().empty());
    // Written back, dynobench's boxes stay boxes, so dynobench can read our copy.
    const std::string yaml = scenarioToYaml(s);
    EXPECT_EQ(yaml.find("polygon"), std::string::npos) << yaml;
    ++files;
  }
  EXPECT_EQ(files, 9);
}

TEST(Dynobench, BoxesBecomeRectangles) {
  const Scenario s = loadScenario(kSource + "/tests/data/dynobench/envs/unicycle1_v0/bugtrap_0.yaml", systemRegistry());
  ASSERT_EQ(s.world.obstacles().size(), 5u);
  const Aabb box = s.world.obstacles()[0].boundingBox();  // center [4.5, 3], size [0.2, 3.2]
  EXPECT_NEAR(box.min_x, 4.4, 1e-12);
  EXPECT_NEAR(box.max_x, 4.6, 1e-12);
  EXPECT_NEAR(box.min_y, 1.4, 1e-12);
  EXPECT_NEAR(box.max_y, 4.6, 1e-12);
  // Without goal_tolerance a dynobench problem keeps dynobench's own test.
  ASSERT_TRUE(s.goal.ball != nullptr);
  EXPECT_EQ(s.goal.ball->metric, GoalDistance::kDynobench);
  EXPECT_EQ(s.goal.ball->radius, kDynobenchGoalTolerance);
  EXPECT_EQ(s.system->name(), "unicycle1_v0");
  EXPECT_EQ(s.system->description().integrator, Integrator::kEuler);
}

void expectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.system->name(), b.system->name());
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal.goal, b.goal.goal);
  EXPECT_EQ(a.goal.position_tolerance, b.goal.position_tolerance);
  EXPECT_EQ(a.goal.yaw_tolerance, b.goal.yaw_tolerance);
  ASSERT_EQ(a.world.obstacles().size(), b.world.obstacles().size());
  for (std::size_t i = 0; i < a.world.obstacles().size(); ++i) {
    const std::vector<Point2>& va = a.world.obstacles()[i].vertices;
    const std::vector<Point2>& vb = b.world.obstacles()[i].vertices;
    ASSERT_EQ(va.size(), vb.size());
    for (std::size_t k = 0; k < va.size(); ++k) {
      EXPECT_EQ(va[k].x, vb[k].x);
      EXPECT_EQ(va[k].y, vb[k].y);
    }
  }
}

TEST(ScenarioYaml, EveryShippedScenarioRoundTrips) {
  for (const std::string name : {"easy", "medium", "hard", "very_hard", "unicycle", "car_with_trailer"}) {
    SCOPED_TRACE(name);
    const Scenario original = loadScenario(shipped(name), systemRegistry());
    const Scenario copy = parseScenario(scenarioToYaml(original), "copy.yaml", systemRegistry());
    expectSameScenario(original, copy);
  }
}

TEST(ScenarioYaml, GoalToleranceAndPolygonsRoundTrip) {
  const std::string text = R"(name: tolerant
environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - {type: polygon, vertices: [[6, 6], [8, 6], [7, 8.5]]}
robots:
  - type: diff_drive
    start: [1, 1, 0.1]
    goal: [9, 2, -3]
goal_tolerance: {position: 0.25, yaw: 0.3}
)";
  const Scenario original = parseScenario(text, "tolerant.yaml", systemRegistry());
  EXPECT_EQ(original.goal.position_tolerance, 0.25);
  EXPECT_EQ(original.goal.yaw_tolerance, 0.3);
  const std::string yaml = scenarioToYaml(original);
  EXPECT_NE(yaml.find("polygon"), std::string::npos);
  expectSameScenario(original, parseScenario(yaml, "copy.yaml", systemRegistry()));
}

TEST(GoalRegion, PositionToleranceAndOptionalYaw) {
  State goal(3);
  goal << 5.0, 5.0, 3.0;
  GoalRegion region{goal, 0.5};
  State x(3);
  x << 5.3, 5.3, 0.0;  // 0.42 m away, yaw free
  EXPECT_TRUE(region.contains(x));
  x << 5.4, 5.4, 3.0;  // 0.57 m away
  EXPECT_FALSE(region.contains(x));

  region.yaw_tolerance = 0.2;
  x << 5.0, 5.0, -3.2;  // 0.08 rad from 3.0 across the wrap-around
  EXPECT_TRUE(region.contains(x));
  x << 5.0, 5.0, 2.7;
  EXPECT_FALSE(region.contains(x));
}

// A valid scenario that each bad-input case breaks in one place.
const std::string kValid = R"(name: valid
environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - {type: box, center: [5, 5], size: [1, 1]}
robots:
  - type: diff_drive
    start: [1, 1, 0]
    goal: [9, 9, 0]
)";

std::string replaced(const std::string& from, const std::string& to) { return testing::replacedIn(kValid, from, to); }

using testing::BadInput;

TEST(ScenarioParse, TheValidBaseParses) {
  const Scenario s = parseScenario(kValid, "valid.yaml", systemRegistry());
  EXPECT_EQ(s.world.obstacles().size(), 1u);
}

// The official BBoE worlds: circles, and buffers that grow obstacles and shrink the bounds.
TEST(ScenarioParse, CirclesAndBuffersBecomeConservativePolygonsAndBounds) {
  const std::string text = replaced("    - {type: box, center: [5, 5], size: [1, 1]}",
                                    "    - {type: circle, center: [5, 5], radius: 1}\n    - {type: box, center: [2, 8], size: [1, 1]}");
  const Scenario plain = parseScenario(text, "circle.yaml", systemRegistry());
  ASSERT_EQ(plain.world.obstacles().size(), 2u);
  for (const Point2& p : plain.world.obstacles()[0].vertices) EXPECT_GE(std::hypot(p.x - 5.0, p.y - 5.0), 1.0);
  const std::string circle_only = replaced("    - {type: box, center: [5, 5], size: [1, 1]}", "    - {type: circle, center: [5, 5], radius: 1}");
  const std::string with_buffers = circle_only.substr(0, circle_only.find("  obstacles:")) +
                                   "  obstacle_buffer: 0.5\n  boundary_buffer: 0.1\n" +
                                   circle_only.substr(circle_only.find("  obstacles:"));
  const Scenario buffered = parseScenario(with_buffers, "buffered.yaml", systemRegistry());
  EXPECT_EQ(buffered.world.bounds().min_x, 0.1);
  EXPECT_EQ(buffered.world.bounds().max_y, 9.9);
  double nearest = INFINITY;
  for (const Point2& p : buffered.world.obstacles()[0].vertices) nearest = std::min(nearest, std::hypot(p.x - 5.0, p.y - 5.0));
  EXPECT_GE(nearest, 1.5);
  EXPECT_LT(nearest, 1.52);
}

// The official BBoE goals: a ball in the system's own distance, velocity included, which the
// writer keeps.
TEST(ScenarioParse, ADistanceGoalIsABallInTheSystemsDistance) {
  const Scenario car = loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/official/car_with_trailer.yaml", systemRegistry());
  State x = car.goal.goal;
  x[0] += 0.5;
  EXPECT_TRUE(car.goal.contains(x));
  x[3] = 2.0;  // sqrt(0.5^2 + (0.25 * 2)^2) = 0.71 > 0.6: arriving too fast
  EXPECT_FALSE(car.goal.contains(x));
  x[0] = car.goal.goal[0];
  EXPECT_TRUE(car.goal.contains(x));  // 0.5 <= 0.6
  x[2] = 3.0;                          // yaw weighs 0 in the official distance
  EXPECT_TRUE(car.goal.contains(x));
  EXPECT_DOUBLE_EQ(car.goal.positionRadius(), 0.6);
  const Scenario again = parseScenario(scenarioToYaml(car), "written.yaml", systemRegistry());
  ASSERT_TRUE(again.goal.ball != nullptr);
  EXPECT_EQ(again.goal.ball->metric, GoalDistance::kSystem);
  EXPECT_EQ(again.goal.ball->radius, 0.6);
  EXPECT_FALSE(again.goal.contains(State(State::Zero(6))));
  EXPECT_THROW(parseScenario(kValid + "goal_tolerance: {distance: 0}\n", "bad.yaml", systemRegistry()), InputError);
}

TEST(ScenarioParse, EveryBadInputNamesTheFileAndField) {
  const std::vector<BadInput> cases = {
      {"unknown system", replaced("diff_drive", "hovercraft"), "robots[0].type"},
      {"short state", replaced("start: [1, 1, 0]", "start: [1, 1]"), "robots[0].start"},
      {"long state", replaced("goal: [9, 9, 0]", "goal: [9, 9, 0, 0]"), "robots[0].goal"},
      {"self-intersecting polygon",
       replaced("{type: box, center: [5, 5], size: [1, 1]}", "{type: polygon, vertices: [[4, 4], [6, 6], [6, 4], [4, 6]]}"),
       "environment.obstacles[0].vertices"},
      {"two-vertex polygon",
       replaced("{type: box, center: [5, 5], size: [1, 1]}", "{type: polygon, vertices: [[4, 4], [6, 6]]}"),
       "environment.obstacles[0].vertices"},
      {"start outside the bounds", replaced("start: [1, 1, 0]", "start: [-1, 1, 0]"), "robots[0].start"},
      {"start touching the bounds", replaced("start: [1, 1, 0]", "start: [0.1, 1, 0]"), "robots[0].start"},
      {"goal in collision", replaced("goal: [9, 9, 0]", "goal: [5.2, 5, 0]"), "robots[0].goal"},
      {"NaN", replaced("start: [1, 1, 0]", "start: [1, .nan, 0]"), "robots[0].start[1]"},
      {"infinity", replaced("size: [1, 1]", "size: [.inf, 1]"), "environment.obstacles[0].size[0]"},
      {"negative size", replaced("size: [1, 1]", "size: [1, -1]"), "environment.obstacles[0].size"},
      {"zero size", replaced("size: [1, 1]", "size: [0, 1]"), "environment.obstacles[0].size"},
      {"not a number", replaced("start: [1, 1, 0]", "start: [one, 1, 0]"), "robots[0].start[0]"},
      {"missing environment", replaced("environment:\n  min: [0, 0]", "world:\n  min: [0, 0]"), "environment"},
      {"missing bounds", replaced("  min: [0, 0]\n", ""), "environment.min"},
      {"missing goal", replaced("    goal: [9, 9, 0]\n", ""), "robots[0].goal"},
      {"missing obstacle size", replaced(", size: [1, 1]", ""), "environment.obstacles[0].size"},
      {"obstacles not a list", replaced("  obstacles:\n    - {type: box, center: [5, 5], size: [1, 1]}", "  obstacles: 3"),
       "environment.obstacles"},
      {"robots not a list", replaced("robots:\n  - type: diff_drive\n    start: [1, 1, 0]\n    goal: [9, 9, 0]\n",
                                     "robots: {type: diff_drive}\n"),
       "robots"},
      {"state not a list", replaced("start: [1, 1, 0]", "start: 1"), "robots[0].start"},
      {"unknown obstacle type", replaced("type: box", "type: sphere"), "environment.obstacles[0].type"},
      {"empty bounds", replaced("max: [10, 10]", "max: [10, 0]"), "environment.max"},
      {"two robots", kValid + "  - type: diff_drive\n    start: [1, 1, 0]\n    goal: [9, 9, 0]\n", "robots"},
      {"non-positive tolerance", kValid + "goal_tolerance: {position: 0}\n", "goal_tolerance.position"},
      {"negative yaw tolerance", kValid + "goal_tolerance: {yaw: -0.1}\n", "goal_tolerance.yaw"},
      {"document not a map", "- 1\n- 2\n", ""},
      {"negative circle radius", replaced("{type: box, center: [5, 5], size: [1, 1]}", "{type: circle, center: [5, 5], radius: -1}"),
       "environment.obstacles[0].radius"},
      {"circle without a centre", replaced("{type: box, center: [5, 5], size: [1, 1]}", "{type: circle, radius: 1}"),
       "environment.obstacles[0].center"},
      {"negative obstacle buffer", replaced("  obstacles:", "  obstacle_buffer: -0.5\n  obstacles:"), "environment.obstacle_buffer"},
      {"NaN boundary buffer", replaced("  obstacles:", "  boundary_buffer: .nan\n  obstacles:"), "environment.boundary_buffer"},
      {"boundary buffer wider than the world", replaced("  obstacles:", "  boundary_buffer: 5\n  obstacles:"),
       "environment.boundary_buffer"},
      {"start inside an obstacle's buffer", replaced("  obstacles:", "  obstacle_buffer: 5\n  obstacles:"), "robots[0].start"},
      {"start inside the boundary buffer", replaced("  obstacles:", "  boundary_buffer: 1\n  obstacles:"), "robots[0].start"},
      // Finite but absurd: a vertex at -1e308 crashed CGAL's overlay in the obstacle area.
      {"vertex at -1e308",
       replaced("{type: box, center: [5, 5], size: [1, 1]}", "{type: polygon, vertices: [[-1e308, 4], [6, 4], [6, 6]]}"),
       "environment.obstacles[0].vertices[0]"},
      {"box centre at 1e300", replaced("center: [5, 5]", "center: [1e300, 5]"), "environment.obstacles[0].center"},
      {"box size of 1e7 m", replaced("size: [1, 1]", "size: [1e7, 1]"), "environment.obstacles[0].size"},
      {"bounds of 1e9 m", replaced("max: [10, 10]", "max: [1e9, 10]"), "environment.max"},
      {"circle radius of 1e300",
       replaced("{type: box, center: [5, 5], size: [1, 1]}", "{type: circle, center: [5, 5], radius: 1e300}"),
       "environment.obstacles[0].radius"},
  };
  testing::expectEachNamesItsFileAndField(cases);
}

TEST(ScenarioParse, StateOutsideTheSystemsBoundsIsRefused) {
  const std::string text = R"(environment: {min: [0, 0], max: [10, 10]}
robots: [{type: unicycle, start: [1, 1, 0, 2, 0], goal: [9, 9, 0, 0, 0]}]
)";
  try {
    parseScenario(text, "fast.yaml", systemRegistry());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "robots[0].start");
    EXPECT_NE(std::string(e.what()).find("state bounds"), std::string::npos) << e.what();
  }
}

TEST(ScenarioParse, SyntaxErrorsNameTheLine) {
  try {
    parseScenario("name: x\nenvironment: {min: [0, 0]\nrobots: []\n", "broken.yaml", systemRegistry());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "broken.yaml");
    EXPECT_EQ(e.field().rfind("line ", 0), 0u) << e.field();
  }
}

TEST(ScenarioParse, NameDefaultsToTheFileStem) {
  const std::string text = replaced("name: valid\n", "");
  EXPECT_EQ(parseScenario(text, "dir/stem.yaml", systemRegistry()).name, "stem");
}

TEST(ScenarioLoad, MissingFileNamesThePath) {
  try {
    loadScenario("/nonexistent/scenario.yaml", systemRegistry());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/scenario.yaml");
  }
}

}  // namespace
}  // namespace bboe

namespace bboe {
namespace {

TEST(ScenarioParse, StateTolerancesHoldTheNamedComponents) {
  const Scenario s = loadScenario(shipped("unicycle"), systemRegistry());
  ASSERT_EQ(s.goal.components.size(), 2u);
  State x = s.goal.goal;
  EXPECT_TRUE(s.goal.contains(x));
  x[3] = 0.06;  // still moving at 0.06 m/s: not at rest
  EXPECT_FALSE(s.goal.contains(x));
  x[3] = -0.05;
  x[4] = 0.05;
  EXPECT_TRUE(s.goal.contains(x));
  const Scenario again = parseScenario(scenarioToYaml(s), "written.yaml", systemRegistry());
  EXPECT_EQ(again.goal.components.size(), 2u);
  EXPECT_FALSE(again.goal.contains(State(State::Zero(5))));
  const std::string head = scenarioToYaml(s).substr(0, scenarioToYaml(s).find("goal_tolerance"));
  for (const auto& [bad, field] : {std::pair{"{state: {speed: 0.1}}", "goal_tolerance.state.speed"},
                                   std::pair{"{state: {v: -1}}", "goal_tolerance.state.v"},
                                   std::pair{"{state: {yaw: 0.1}}", "goal_tolerance.state.yaw"},
                                   std::pair{"{distance: 0.5, dynobench: 0.03}", "goal_tolerance.dynobench"},
                                   std::pair{"{dynobnech: 0.03}", "goal_tolerance.dynobnech"}}) {
    try {
      parseScenario(head + "goal_tolerance: " + bad + "\n", "bad.yaml", systemRegistry());
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << bad;
    }
  }
}

}  // namespace
}  // namespace bboe
