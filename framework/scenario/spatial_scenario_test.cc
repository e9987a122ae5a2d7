// Scenario files of spatial systems: 3-D environments of cuboids, the quadrotor's goal ball,
// and the refusals that keep planar and spatial parts from mixing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "framework/scenario/scenario_test_support.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const std::string kQuadrotorWorld = BBOE_SOURCE_DIR "/experiments/scenarios/official/quadrotor_narrow.yaml";

const std::string kValid = R"(environment:
  min: [0, 0, 0]
  max: [10, 10, 4]
  obstacles:
    - {type: cuboid, min: [4, 4, 0], max: [6, 6, 2]}
robots:
  - type: quadrotor_6d
    start: [1, 1, 1, 0, 0, 0]
    goal: [9, 9, 1, 0, 0, 0]
)";

std::string replaced(const std::string& from, const std::string& to) { return testing::replacedIn(kValid, from, to); }

TEST(SpatialScenario, TheOfficialQuadrotorWorldIsItsEightCuboidsWithTheirBuffers) {
  const Scenario s = loadScenario(kQuadrotorWorld, systemRegistry());
  EXPECT_TRUE(s.world.spatial());
  EXPECT_EQ(s.world.cuboids().size(), 8u);
  EXPECT_EQ(s.world.obstacleMargin(), 0.375);
  EXPECT_EQ(s.world.spatialBounds().max_z, 9.9);
  // The holes' free tube for the centre: 0.25 + 0.375 from each side of the 4 x 3 m hole.
  Footprint f;
  s.system->footprint((State(6) << 14, 12, 5.874, 0, 0, 0).finished(), f);
  EXPECT_TRUE(s.world.isValid(f));
  s.system->footprint((State(6) << 14, 12, 5.876, 0, 0, 0).finished(), f);
  EXPECT_FALSE(s.world.isValid(f));
  // The goal: the unweighted 6-D ball of radius 2, velocities included.
  EXPECT_TRUE(s.goal.contains((State(6) << 35, 28, 7, 0.5, 0.5, 0.5).finished()));
  EXPECT_FALSE(s.goal.contains((State(6) << 34.1, 28, 7, 0.5, 0.5, 0.5).finished()));
  EXPECT_DOUBLE_EQ(s.goal.positionRadius(), 2.0);
  EXPECT_DOUBLE_EQ(s.system->positionDistance(s.start, s.goal.goal), std::hypot(32.0, 16.0, 2.0));
}

TEST(SpatialScenario, ItRoundTripsThroughYaml) {
  const Scenario original = loadScenario(kQuadrotorWorld, systemRegistry());
  const Scenario copy = parseScenario(scenarioToYaml(original), "copy.yaml", systemRegistry());
  EXPECT_EQ(scenarioToYaml(copy), scenarioToYaml(original));
  ASSERT_EQ(copy.world.cuboids().size(), original.world.cuboids().size());
  EXPECT_EQ(copy.world.cuboids()[3].min_z, 6.5);
  EXPECT_EQ(copy.world.obstacleMargin(), original.world.obstacleMargin());
  EXPECT_EQ(copy.goal.ball->radius, 2.0);
}

TEST(SpatialScenario, EveryBadInputNamesTheFileAndField) {
  const std::vector<testing::BadInput> cases = {
      {"planar bounds for a spatial robot", replaced("min: [0, 0, 0]\n  max: [10, 10, 4]", "min: [0, 0]\n  max: [10, 10]"), "environment.min"},
      {"a planar obstacle in a 3-D world", replaced("{type: cuboid, min: [4, 4, 0], max: [6, 6, 2]}", "{type: box, center: [5, 5], size: [1, 1]}"),
       "environment.obstacles[0].type"},
      {"an inverted cuboid", replaced("max: [6, 6, 2]", "max: [6, 6, -1]"), "environment.obstacles[0].max"},
      {"a cuboid corner of NaN", replaced("min: [4, 4, 0]", "min: [4, .nan, 0]"), "environment.obstacles[0].min[1]"},
      {"no height", replaced("max: [10, 10, 4]", "max: [10, 10, 0]"), "environment.max"},
      {"start inside the cuboid", replaced("start: [1, 1, 1, 0, 0, 0]", "start: [5, 5, 1, 0, 0, 0]"), "robots[0].start"},
      {"start below the floor", replaced("start: [1, 1, 1, 0, 0, 0]", "start: [1, 1, 0.1, 0, 0, 0]"), "robots[0].start"},
      {"start too fast", replaced("start: [1, 1, 1, 0, 0, 0]", "start: [1, 1, 1, 0.6, 0, 0]"), "robots[0].start"},
      {"a yaw tolerance", kValid + "goal_tolerance: {yaw: 0.1}\n", "goal_tolerance.yaw"},
      {"a tolerance on z", kValid + "goal_tolerance: {state: {z: 0.1}}\n", "goal_tolerance.state.z"},
      {"a planar robot in a 3-D world", replaced("type: quadrotor_6d\n    start: [1, 1, 1, 0, 0, 0]\n    goal: [9, 9, 1, 0, 0, 0]",
                                                 "type: diff_drive\n    start: [1, 1, 0]\n    goal: [9, 9, 0]"),
       "environment.min"},
  };
  testing::expectEachNamesItsFileAndField(cases);
}

}  // namespace
}  // namespace bboe
