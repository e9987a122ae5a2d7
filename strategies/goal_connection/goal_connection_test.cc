#include "strategies/goal_connection/goal_connection.h"

#include <gtest/gtest.h>

#include "strategies/registries.h"
#include "framework/validation/validator.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const std::string kProblems = std::string(BBOE_SOURCE_DIR) + "/tests/data/dynobench/envs/";

TEST(GoalConnection, SteersANearbyStateIntoDynobenchsGoal) {
  const Scenario s = loadScenario(kProblems + "unicycle1_v0/kink_0.yaml", systemRegistry());
  State near = s.goal.goal;
  near[0] -= 0.15;
  near[1] += 0.05;
  near[2] += 0.1;
  ASSERT_FALSE(s.goal.contains(near));
  const std::optional<std::vector<Control>> controls = connectToGoal(s, near, {});
  ASSERT_TRUE(controls.has_value());
  State x = near;
  for (const Control& u : *controls) {
    EXPECT_TRUE(s.system->controlInBounds(u));
    x = s.system->step(x, u);
  }
  EXPECT_TRUE(s.goal.contains(x));
  EXPECT_LT(dynobenchDistance(*s.system, x, s.goal.goal), kDynobenchGoalTolerance);
}

TEST(GoalConnection, RefusesWhatItCannotReach) {
  const Scenario s = loadScenario(kProblems + "unicycle1_v0/parallelpark_0.yaml", systemRegistry());
  State far = s.start;  // metres away: 30 steps at 0.5 m/s cannot close it
  EXPECT_FALSE(connectToGoal(s, far, {.steps = 5}).has_value());
}

// With the step, a bundle planner meets dynobench's own goal test, and the validator agrees.
TEST(GoalConnection, ConnectedPlannerSolutionsPassTheValidator) {
  for (const char* problem : {"unicycle1_v0/kink_0.yaml", "unicycle2_v0/parallelpark_0.yaml"}) {
    const Scenario s = loadScenario(kProblems + problem, systemRegistry());
    std::unique_ptr<Planner> planner = plannerRegistry().make("bboe+connect");
    const PlanResult r = setupAndSolve(*planner, {&s, nullptr, "default", 1}, 30.0);
    ASSERT_TRUE(r.solution.solved) << problem;
    const ValidationReport report = validateSolution(s, r.solution);
    EXPECT_TRUE(report.valid) << problem << ": " << report.verdict;
    EXPECT_EQ(r.solution.planner_name, "bboe+connect");
  }
}

}  // namespace
}  // namespace bboe
