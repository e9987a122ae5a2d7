#include "framework/scenario/random_scenario.h"

#include <gtest/gtest.h>

#include "framework/core/input_error.h"
#include "framework/scenario/free_space_grid.h"
#include "framework/world/state_validity_checker.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

double coverage(const World& world) { return world.obstacleArea() / (kRandomWorldSize * kRandomWorldSize); }

void expectSolvableBenchmarkWorld(const Scenario& s, double target_coverage) {
  EXPECT_NEAR(coverage(s.world), target_coverage, 0.03);
  const double distance = s.system->positionDistance(s.start, s.goal.goal);
  EXPECT_GE(distance, kMinStartGoalDistance);
  EXPECT_LE(distance, kMaxStartGoalDistance);
  const StateValidityChecker checker(*s.system, s.world);
  ValidityWorkspace workspace;
  EXPECT_TRUE(checker.isValid(s.start, workspace));
  EXPECT_TRUE(checker.isValid(s.goal.goal, workspace));
  EXPECT_TRUE(freeSpaceOf(s.world, s.system->boundingRadius())
                  .connected({s.start[0], s.start[1]}, {s.goal.goal[0], s.goal.goal[1]}));
}

TEST(RandomScenario, EveryDifficultyIsWithinCoverageAndConnected) {
  for (const Difficulty& difficulty : difficulties()) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(difficulty.name + " seed " + std::to_string(seed));
      const Scenario s = generateRandomScenario(difficulty.name, seed, systemRegistry());
      EXPECT_EQ(s.system->name(), "diff_drive");
      expectSolvableBenchmarkWorld(s, difficulty.coverage);
    }
  }
}

TEST(RandomScenario, TheSameSeedGivesTheSameScenario) {
  const std::string a = scenarioToYaml(generateRandomScenario("hard", 7, systemRegistry()));
  const std::string b = scenarioToYaml(generateRandomScenario("hard", 7, systemRegistry()));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, scenarioToYaml(generateRandomScenario("hard", 8, systemRegistry())));
}

TEST(RandomScenario, ParsesBackAfterWriting) {
  const Scenario original = generateRandomScenario("very_hard", 11, systemRegistry());
  const std::string yaml = scenarioToYaml(original);
  const Scenario copy = parseScenario(yaml, "random.yaml", systemRegistry());
  EXPECT_EQ(copy.name, original.name);
  EXPECT_EQ(copy.world.obstacles().size(), original.world.obstacles().size());
  EXPECT_EQ(copy.start, original.start);
  EXPECT_EQ(scenarioToYaml(copy), yaml);
}

TEST(RandomScenario, OtherSystemsStartStraightAndAtRest) {
  for (const std::string system : {"unicycle", "car_with_trailer"}) {
    SCOPED_TRACE(system);
    const Scenario s = generateRandomScenario("medium", 5, systemRegistry(), system);
    EXPECT_EQ(s.system->name(), system);
    expectSolvableBenchmarkWorld(s, difficultyByName("medium").coverage);
    for (int i = 3; i < s.start.size(); ++i) {
      // Velocities are zero; a trailer's yaw equals the car's.
      EXPECT_TRUE(s.start[i] == 0.0 || s.start[i] == s.start[2]) << "component " << i;
    }
  }
}

TEST(RandomScenario, UnknownNamesAreInputErrors) {
  try {
    generateRandomScenario("impossible", 1, systemRegistry());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "difficulty");
  }
  try {
    generateRandomScenario("easy", 1, systemRegistry(), "hovercraft");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "system");
  }
  // Random worlds are planar: a spatial robot is refused, not placed in a world it cannot read back.
  try {
    generateRandomScenario("easy", 1, systemRegistry(), "quadrotor_6d");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "system");
  }
}

}  // namespace
}  // namespace bboe
