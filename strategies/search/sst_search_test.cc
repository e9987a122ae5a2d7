#include "strategies/search/sst_search.h"

#include <gtest/gtest.h>

#include "strategies/registries.h"
#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const Scenario& hard() {
  static const Scenario scenario = loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/hard.yaml", systemRegistry());
  return scenario;
}

PlanResult plan(const std::string& name, const std::vector<std::pair<std::string, std::string>>& params, std::uint64_t seed) {
  std::unique_ptr<Planner> planner = plannerRegistry().make(name);
  for (const auto& [key, value] : params) planner->params().set(key, value);
  PlanningProblem problem;
  problem.scenario = &hard();
  problem.seed = seed;
  return planner->solve(problem, Termination(600.0, 200000));
}

// With both radii 0 every new state is a witness of its own and the extended node is the
// nearest one: SST is then the goal-biased RRT, draw for draw.
TEST(SstSearch, WithZeroRadiiItIsRrtDrawForDraw) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult sst = plan("sst", {{"selection_radius", "0"}, {"pruning_radius", "0"}}, seed);
    const PlanResult rrt = plan("rrt", {}, seed);
    ASSERT_TRUE(sst.solution.solved);
    EXPECT_EQ(sst.statistics.iterations, rrt.statistics.iterations) << "seed " << seed;
    EXPECT_EQ(sst.statistics.forward_tree_size, rrt.statistics.forward_tree_size) << "seed " << seed;
    ASSERT_EQ(sst.solution.segments.size(), rrt.solution.segments.size());
    for (std::size_t i = 0; i < sst.solution.segments.size(); ++i) EXPECT_EQ(sst.solution.segments[i].end, rrt.solution.segments[i].end);
  }
}

// Pruning keeps the tree sparse: with witness balls of 0.5 m it holds fewer nodes per
// iteration than without, and still solves, validated.
TEST(SstSearch, PruningThinsTheTreeAndStillSolves) {
  std::uint64_t pruned_nodes = 0, pruned_iterations = 0, plain_nodes = 0, plain_iterations = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlanResult pruned = plan("sst", {{"selection_radius", "1.0"}, {"pruning_radius", "0.5"}}, seed);
    ASSERT_TRUE(pruned.solution.solved) << "seed " << seed;
    EXPECT_TRUE(validateSolution(hard(), pruned.solution).valid) << "seed " << seed;
    pruned_nodes += pruned.statistics.forward_tree_size;
    pruned_iterations += pruned.statistics.iterations;
    const PlanResult plain = plan("sst", {{"selection_radius", "0"}, {"pruning_radius", "0"}}, seed);
    plain_nodes += plain.statistics.forward_tree_size;
    plain_iterations += plain.statistics.iterations;
  }
  EXPECT_LT(static_cast<double>(pruned_nodes) / pruned_iterations, 0.8 * plain_nodes / plain_iterations);
}

}  // namespace
}  // namespace bboe
