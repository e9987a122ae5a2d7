// The connecting search (db_rrt_c): every solution it reports was closed across its seam and
// validates independently; the trees met at least once before, and no sooner than they could.
#include <gtest/gtest.h>

#include <map>

#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"
#include "strategies/registries.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const Scenario& shipped(const std::string& name) {
  static std::map<std::string, Scenario> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it = cache.emplace(name, loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/" + name + ".yaml", systemRegistry())).first;
  }
  return it->second;
}

PlanResult plan(const std::string& scenario, std::uint64_t seed, std::uint64_t iterations,
                const std::vector<std::pair<std::string, std::string>>& params = {}) {
  std::unique_ptr<Planner> planner = plannerRegistry().make("db_rrt_c");
  for (const auto& [key, value] : params) planner->params().set(key, value);
  PlanningProblem problem;
  problem.scenario = &shipped(scenario);
  problem.seed = seed;
  return setupAndSolve(*planner, problem, 600.0, iterations);
}

class DbRrtC : public ::testing::TestWithParam<std::string> {};

TEST_P(DbRrtC, EverySolutionIsClosedAcrossItsSeamAndValidates) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PlanResult r = plan(GetParam(), seed, 20000);
    const PlannerStatistics& s = r.statistics;
    if (!r.solution.solved) {
      EXPECT_EQ(s.seams_closed, 0u) << seed;
      continue;
    }
    ++solved;
    EXPECT_TRUE(validateSolution(shipped(GetParam()), r.solution).valid) << GetParam() << " seed " << seed;
    EXPECT_EQ(s.seams_closed, 1u) << seed;
    EXPECT_GE(s.seam_connections, 1u) << seed;
    EXPECT_GE(s.time_to_first_connection_s, 0.0) << seed;
    EXPECT_LE(s.time_to_first_connection_s, s.time_to_first_solution_s) << seed;
    EXPECT_GT(s.reverse_tree_size, 1u) << seed;
  }
  EXPECT_GE(solved, 2) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenes, DbRrtC, ::testing::Values("easy", "car_with_trailer"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace bboe
