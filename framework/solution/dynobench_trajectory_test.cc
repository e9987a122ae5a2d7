#include "framework/solution/dynobench_trajectory.h"

#include <gtest/gtest.h>

#include <fstream>

#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const std::string kData = std::string(BBOE_SOURCE_DIR) + "/tests/data/dynobench/";

struct Problem {
  std::string system;
  std::string name;
};

const Problem kProblems[] = {{"unicycle1_v0", "bugtrap_0"}, {"unicycle1_v0", "kink_0"}, {"unicycle1_v0", "parallelpark_0"},
                             {"unicycle2_v0", "bugtrap_0"}, {"unicycle2_v0", "kink_0"}, {"unicycle2_v0", "parallelpark_0"},
                             {"car1_v0", "bugtrap_0"},      {"car1_v0", "kink_0"},      {"car1_v0", "parallelpark_0"}};

Scenario problemScenario(const Problem& p) {
  return loadScenario(kData + "envs/" + p.system + "/" + p.name + ".yaml", systemRegistry());
}

Solution imported(const Problem& p, const Scenario& scenario) {
  const std::string path = kData + "solutions/" + p.system + "/" + p.name + "_idbastar_v0_opt.yaml";
  return solutionFromDynobench(loadDynobenchTrajectory(path, *scenario.system), *scenario.system, scenario.name);
}

// Eight of iDb-A*'s nine solutions validate under dynobench's own goal test. car1_v0/kink_0
// jackknifes: 33 of its 257 states hold |yaw0 - yaw1| up to 0.78574 rad, beyond the model's
// diff_max_abs of pi / 4 (0.785398); dynobench's Trajectory::check tests box bounds only, so it
// never sees that. The validator refuses it at the first such state.
TEST(DynobenchTrajectory, IdbAStarReferenceSolutionsValidateExceptOneThatJackknifes) {
  for (const Problem& p : kProblems) {
    const Scenario scenario = problemScenario(p);
    const ValidationReport report = validateSolution(scenario, imported(p, scenario));
    if (p.system == "car1_v0" && p.name == "kink_0") {
      EXPECT_FALSE(report.valid);
      EXPECT_EQ(report.failed_segment, 18) << report.verdict;
      EXPECT_NE(report.verdict.find("out of the state bounds"), std::string::npos) << report.verdict;
      continue;
    }
    EXPECT_TRUE(report.valid) << p.system << "/" << p.name << ": " << report.verdict;
  }
}

TEST(DynobenchTrajectory, DynobenchProblemsUseDynobenchsWholeStateGoal) {
  const Scenario car = problemScenario({"car1_v0", "parallelpark_0"});
  ASSERT_TRUE(car.goal.ball != nullptr);
  EXPECT_EQ(car.goal.ball->metric, GoalDistance::kDynobench);
  EXPECT_DOUBLE_EQ(car.goal.ball->radius, kDynobenchGoalTolerance);
  State x = car.goal.goal;
  EXPECT_TRUE(car.goal.contains(x));
  x[3] += 0.29;  // the trailer 0.29 rad off: the position is exact, the hitch is not
  EXPECT_FALSE(car.goal.contains(x));
  x = car.goal.goal;
  x[0] += 0.029;  // dynobench's test is strict: w0 |dxy| < 0.03
  EXPECT_TRUE(car.goal.contains(x));
  x[2] += 0.01;  // + 0.5 * 0.01: the weighted sum now exceeds 0.03
  EXPECT_FALSE(car.goal.contains(x));
}

TEST(DynobenchTrajectory, ASolutionEndingOffTheHitchGoalFailsValidation) {
  const Problem p{"car1_v0", "parallelpark_0"};
  Scenario scenario = problemScenario(p);
  Solution solution = imported(p, scenario);
  // The same solution against a goal whose trailer heading differs by 0.29 rad: the position
  // still matches, so only a whole-state test refuses it.
  scenario.goal.goal[3] += 0.29;
  const ValidationReport report = validateSolution(scenario, solution);
  EXPECT_FALSE(report.valid);
  EXPECT_NE(report.verdict.find("not in the goal region"), std::string::npos) << report.verdict;
  scenario.goal.goal[3] -= 0.29;
  EXPECT_TRUE(validateSolution(scenario, solution).valid);
}

TEST(DynobenchTrajectory, ExportThenImportGivesTheSameSolution) {
  const Problem p{"unicycle2_v0", "parallelpark_0"};
  const Scenario scenario = problemScenario(p);
  const Solution solution = imported(p, scenario);
  const std::string path = ::testing::TempDir() + "/exported.yaml";
  std::ofstream(path) << dynobenchTrajectoryYaml(solution, *scenario.system);
  const DynobenchTrajectory again = loadDynobenchTrajectory(path, *scenario.system);
  int steps = 0;
  for (const Segment& s : solution.segments) steps += static_cast<int>(std::lround(s.duration / scenario.system->dt()));
  EXPECT_EQ(static_cast<int>(again.actions.size()), steps);
  const Solution round_trip = solutionFromDynobench(again, *scenario.system, scenario.name);
  ASSERT_EQ(round_trip.segments.size(), solution.segments.size());
  EXPECT_LT((round_trip.segments.back().end - solution.segments.back().end).norm(), 1e-5);
}

TEST(DynobenchTrajectory, MalformedFilesNameTheField) {
  const std::string path = ::testing::TempDir() + "/bad.yaml";
  std::ofstream(path) << "states:\n  - [0, 0, 0]\n  - [0, 0]\nactions:\n  - [0, 0]\n";
  const std::shared_ptr<const System> system = systemRegistry().makeDefault("unicycle1_v0");
  try {
    loadDynobenchTrajectory(path, *system);
    FAIL() << "accepted a short state";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "states[1]");
  }
  std::ofstream(path) << "states:\n  - [0, 0, 0]\nactions:\n  - [0, 0]\n";
  EXPECT_THROW(loadDynobenchTrajectory(path, *system), InputError);
  std::ofstream(path) << "states:\n  - [0, 0, .nan]\n  - [0, 0, 0]\nactions:\n  - [0, 0]\n";
  EXPECT_THROW(loadDynobenchTrajectory(path, *system), InputError);
}

}  // namespace
}  // namespace bboe
