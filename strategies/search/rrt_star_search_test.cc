#include "strategies/search/rrt_star_search.h"

#include <gtest/gtest.h>

#include "framework/core/input_error.h"
#include "strategies/registries.h"
#include "framework/validation/validator.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

// 10 x 10 m with two boxes between the start (1, 1) and the goal (9, 9).
constexpr const char* kScenarioYaml = R"(
name: rrt_star_test
environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [4, 3]
      size: [2, 2]
    - type: box
      center: [6, 7]
      size: [2, 2]
robots:
  - type: diff_drive
    start: [1, 1, 0]
    goal: [9, 9, 0]
goal_tolerance:
  position: 0.5
)";

// Through the registration, as `bboe plan --planner rrt_star` makes it.
std::unique_ptr<Planner> makeRrtStar() { return plannerRegistry().make("rrt_star"); }

class RrtStarTest : public ::testing::Test {
 protected:
  RrtStarTest() : scenario_(parseScenario(kScenarioYaml, "rrt_star_test.yaml", systemRegistry())) {}

  PlanResult solve(std::uint64_t seed, const Termination& termination, bool continue_after_first = false) const {
    std::unique_ptr<Planner> planner = makeRrtStar();
    planner->params().set("continue_after_first", continue_after_first ? "true" : "false");
    PlanningProblem problem;
    problem.scenario = &scenario_;
    problem.seed = seed;
    problem.sketch_trees = true;
    return planner->solve(problem, termination);
  }

  Scenario scenario_;
};

TEST_F(RrtStarTest, SolvesTheEasyScenarioWithValidSolutionsForSeedsOneToTen) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const PlanResult r = solve(seed, Termination(120.0, 200000));
    ASSERT_TRUE(r.solution.solved) << "seed " << seed;
    const ValidationReport report = validateSolution(scenario_, r.solution);
    EXPECT_TRUE(report.valid) << "seed " << seed << ": " << report.verdict;
    EXPECT_LE(r.solution.cost, r.statistics.first_solution_cost) << "seed " << seed << ": the first iteration to solve may improve it";
    EXPECT_GE(r.statistics.time_to_first_solution_s, 0.0);
    EXPECT_TRUE(r.statistics.cost_over_time.empty()) << "stops at the first solution by default";
    EXPECT_EQ(r.statistics.forward_tree_size, r.forward_tree.nodes.size());
    EXPECT_GT(r.statistics.propagation_attempts, r.statistics.iterations);
  }
}

TEST_F(RrtStarTest, ContinuingNeverWorsensTheCostAndReturnsTheBest) {
  const PlanResult r = solve(1, Termination(600.0, 4000), true);
  ASSERT_TRUE(r.solution.solved);
  EXPECT_EQ(r.statistics.iterations, 4000u) << "runs to the termination";
  const std::vector<CostSample>& samples = r.statistics.cost_over_time;
  ASSERT_FALSE(samples.empty());
  EXPECT_DOUBLE_EQ(samples.front().cost, r.statistics.first_solution_cost);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_LT(samples[i].cost, samples[i - 1].cost) << "sample " << i;
    EXPECT_GE(samples[i].time_s, samples[i - 1].time_s) << "sample " << i;
  }
  EXPECT_DOUBLE_EQ(r.solution.cost, samples.back().cost);
  EXPECT_LT(r.solution.cost, r.statistics.first_solution_cost) << "choose-parent and rewire improve on the first";
  const ValidationReport report = validateSolution(scenario_, r.solution);
  EXPECT_TRUE(report.valid) << report.verdict;
}

TEST_F(RrtStarTest, SameSeedGivesTheSameSolution) {
  const PlanResult a = solve(7, Termination(600.0, 1500), true);
  const PlanResult b = solve(7, Termination(600.0, 1500), true);
  ASSERT_TRUE(a.solution.solved);
  EXPECT_EQ(a.statistics.propagation_attempts, b.statistics.propagation_attempts);
  EXPECT_EQ(a.statistics.forward_tree_size, b.statistics.forward_tree_size);
  EXPECT_DOUBLE_EQ(a.solution.cost, b.solution.cost);
  ASSERT_EQ(a.solution.segments.size(), b.solution.segments.size());
  for (std::size_t i = 0; i < a.solution.segments.size(); ++i) {
    EXPECT_EQ(a.solution.segments[i].control, b.solution.segments[i].control) << "segment " << i;
    EXPECT_EQ(a.solution.segments[i].duration, b.solution.segments[i].duration) << "segment " << i;
    EXPECT_EQ(a.solution.segments[i].end, b.solution.segments[i].end) << "segment " << i;
  }
}

TEST_F(RrtStarTest, RejectsAConnectToleranceOutOfRange) {
  std::unique_ptr<Planner> planner = makeRrtStar();
  EXPECT_THROW(planner->params().set("connect_tolerance", "-1"), InputError);
}

}  // namespace
}  // namespace bboe
