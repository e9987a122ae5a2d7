// The bidirectional search (Alg. 1): r_k, role dispatch, exploitation, and that the results
// of the shared search did not move when its bookkeeping was made cheaper.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "framework/core/input_error.h"
#include "strategies/registries.h"
#include "framework/scenario/scenario.h"
#include "strategies/search/heuristic_radius.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const Scenario& scenario(const std::string& name) {
  static std::map<std::string, Scenario> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it = cache.emplace(name, loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/" + name + ".yaml", systemRegistry())).first;
  }
  return it->second;
}

PlanResult plan(const std::string& planner_name, const std::string& scenario_name, std::uint64_t seed, std::uint64_t iterations,
                const std::vector<std::pair<std::string, std::string>>& params = {}) {
  std::unique_ptr<Planner> planner = plannerRegistry().make(planner_name);
  for (const auto& [key, value] : params) planner->params().set(key, value);
  PlanningProblem problem;
  problem.scenario = &scenario(scenario_name);
  problem.seed = seed;
  return setupAndSolve(*planner, problem, 600.0, iterations);
}

TEST(HeuristicRadius, IsDeltaHrForASingleReverseNode) {
  EXPECT_EQ(heuristicRadius(10.0, 3.0, 1.0, 3.0), 3.0);
  EXPECT_EQ(heuristicRadius(10.0, 3.0, 0.0, 3.0), 3.0);
}

TEST(HeuristicRadius, FollowsTheFormulaBelowTheCap) {
  const double n = 5000.0;
  const double formula = 10.0 * std::pow(std::log(n) / n, 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(heuristicRadius(10.0, 100.0, n, 3.0), formula);
  EXPECT_DOUBLE_EQ(heuristicRadius(10.0, 0.5, n, 3.0), 0.5);
  EXPECT_GT(heuristicRadius(10.0, 100.0, 100.0, 3.0), heuristicRadius(10.0, 100.0, 1000.0, 3.0));
}

// delta_reach (the authors' code): reverse nodes near a forward node that exploitation added
// stop being targets. At 0 the search is the same draw for draw; a reach that covers the world
// changes which nodes exploitation aims at, so the run differs.
TEST(BidirectionalSearch, DeltaReachChangesTargetsOnlyWhenPositive) {
  for (const std::string name : {"bboe", "gbrrt"}) {
    const PlanResult off = plan(name, "medium", 3, 600, {{"p_exploit", "0.8"}});
    const PlanResult zero = plan(name, "medium", 3, 600, {{"p_exploit", "0.8"}, {"delta_reach", "0"}});
    EXPECT_EQ(off.statistics.exploit_successes, zero.statistics.exploit_successes) << name;
    EXPECT_EQ(off.statistics.forward_tree_size, zero.statistics.forward_tree_size) << name;
    EXPECT_EQ(off.statistics.propagation_attempts, zero.statistics.propagation_attempts) << name;
    const PlanResult wide = plan(name, "medium", 3, 600, {{"p_exploit", "0.8"}, {"delta_reach", "100"}});
    EXPECT_NE(off.statistics.propagation_attempts, wide.statistics.propagation_attempts) << name;
  }
}

TEST(BidirectionalSearch, EveryIterationTakesOneForwardRole) {
  for (const std::string name : {"bboe", "gbrrt"}) {
    const PlannerStatistics st = plan(name, "medium", 3, 600).statistics;
    // An exploit step without a valid expansion falls back to exploration (Alg. 1 line 24),
    // and a failed exploration to a random step (line 28), as does every non-exploit step.
    EXPECT_LE(st.exploit_successes + st.exploit_failures, st.exploit_steps) << name;
    EXPECT_EQ(st.explore_steps, st.exploit_steps - st.exploit_successes) << name;
    EXPECT_GE(st.random_steps, st.iterations - st.exploit_steps) << name;
    EXPECT_LE(st.random_steps, st.iterations - st.exploit_steps + st.explore_steps) << name;
    EXPECT_GT(st.exploit_steps, 0u) << name;
    EXPECT_GT(st.exploit_successes, 0u) << name;
    EXPECT_GT(st.random_steps, 0u) << name;
  }
}

TEST(BidirectionalSearch, RankZeroOutcomesAreCountedPerRoleAndSurviveJson) {
  const PlannerStatistics st = plan("bboe", "medium", 3, 600).statistics;
  std::uint64_t tries = 0, failures = 0;
  for (std::size_t r = 0; r < PlannerStatistics::kRank0Roles.size(); ++r) {
    tries += st.rank0_tries_by_role[r];
    failures += st.rank0_failures_by_role[r];
    EXPECT_LE(st.rank0_failures_by_role[r], st.rank0_tries_by_role[r]);
  }
  EXPECT_EQ(tries, st.first_rank_successes + st.rank0_failures);
  EXPECT_EQ(failures, st.rank0_failures);
  EXPECT_GT(st.rank0_tries_by_role[3], 0u);  // the reverse tree ranks at every expansion
  EXPECT_GT(st.rank0_tries_by_role[1], 0u);  // and exploitation does
  EXPECT_EQ(st.rank0_tries_by_role[2], 0u);  // bboe's random steps (Alg. 3) never rank
  const PlannerStatistics back = PlannerStatistics::fromJson(st.toJson());
  EXPECT_EQ(back.rank0_tries_by_role, st.rank0_tries_by_role);
  EXPECT_EQ(back.rank0_failures_by_role, st.rank0_failures_by_role);
}

TEST(BidirectionalSearch, PExploitZeroNeverExploits) {
  const PlannerStatistics st = plan("bboe", "medium", 2, 300, {{"p_exploit", "0"}}).statistics;
  EXPECT_EQ(st.exploit_steps, 0u);
  EXPECT_EQ(st.explore_steps, 0u);
  EXPECT_EQ(st.random_steps, st.iterations);
}

TEST(BidirectionalSearch, PExploitOneTakesRandomStepsOnlyAfterFailedExploration) {
  const PlannerStatistics st = plan("bboe", "medium", 2, 300, {{"p_exploit", "1"}}).statistics;
  EXPECT_EQ(st.exploit_steps, st.iterations);
  EXPECT_LE(st.random_steps, st.explore_steps);
  EXPECT_EQ(st.explore_steps, st.exploit_steps - st.exploit_successes);
}

TEST(BidirectionalSearch, LargeHeuristicRadiiStillSolve) {
  // The radius that made the old re-keying quadratic; iteration budgets keep this deterministic.
  for (const std::string delta : {"3", "7", "10"}) {
    const PlanResult r = plan("gbrrt", "easy", 1, 20000, {{"delta_hr", delta}});
    EXPECT_TRUE(r.solution.solved) << "delta_hr " << delta;
  }
}

// Solutions of main at 0ffc566 (before the ranking, timer and queue changes), `bboe plan
// experiments/scenarios/medium.yaml --planner P --seed S --max-iterations 1500`: what the
// planners compute must not have moved. The bidirectional planners run with the queue they had
// then (queue_key=g_d_h, queue_update=radius). Re-pinned once, when the continuous check
// (issue 27) began to refuse motions whose sweep collides between two clear steps: the same
// command at that commit.
struct Golden {
  const char* planner;
  std::uint64_t seed;
  bool solved;
  double cost;
  std::uint64_t propagation_attempts;
  std::uint64_t collision_checks;
};

// Planned on medium for 1500 iterations with these parameters, the run is the pinned one.
void expectPinned(const Golden& g, const std::vector<std::pair<std::string, std::string>>& params) {
  const PlanResult r = plan(g.planner, "medium", g.seed, 1500, params);
    EXPECT_EQ(r.solution.solved, g.solved) << g.planner << " seed " << g.seed;
    EXPECT_EQ(r.solution.cost, g.cost) << g.planner << " seed " << g.seed;
    EXPECT_EQ(r.statistics.propagation_attempts, g.propagation_attempts) << g.planner << " seed " << g.seed;
    EXPECT_EQ(r.statistics.collision_checks, g.collision_checks) << g.planner << " seed " << g.seed;
}

const std::vector<std::pair<std::string, std::string>> kLandedQueue = {{"queue_key", "g_d_h"}, {"queue_update", "radius"}};

TEST(BidirectionalSearch, ResultsAreBitIdenticalToTheLandedMain) {
  const Golden golden[] = {
      {"gbrrt", 1, false, 0.0, 30060, 312985},
      {"gbrrt", 2, false, 0.0, 30070, 317149},
      {"rrt", 1, true, 32.49572719739878, 7310, 78103},
      {"rrt", 2, true, 35.069466114427684, 8840, 95073},
      {"rrt_star", 2, true, 33.96497602082401, 28880, 320333},
      {"bboe", 1, false, 0.0, 6278, 48685},
      {"bboe", 2, true, 33.477845469068356, 5277, 37115},
  };
  for (const Golden& g : golden) {
    const bool bidirectional = std::string(g.planner) == "gbrrt" || std::string(g.planner) == "bboe";
    expectPinned(g, bidirectional ? kLandedQueue : std::vector<std::pair<std::string, std::string>>{});
  }
}

// The same pin at today's defaults (queue_key=d_h, queue_update=nearest), `bboe plan
// experiments/scenarios/medium.yaml --planner P --seed S --max-iterations 1500` at the commit
// that made them the defaults, re-pinned with the continuous check.
TEST(BidirectionalSearch, ResultsAtTheAuthorsQueueAreBitIdenticalToTheirPin) {
  const Golden golden[] = {
      {"gbrrt", 1, true, 36.807939235931116, 19760, 209827},
      {"gbrrt", 2, true, 40.83795851795551, 12070, 125044},
      {"bboe", 1, true, 34.75542687815767, 2084, 14693},
      {"bboe", 2, true, 47.34277094037439, 7195, 47470},
  };
  for (const Golden& g : golden) {
    expectPinned(g, {});
  }
}

// The hover (docs/design-notes.md, "The exploitation queue"): with g in the key, a forward node
// that sits on a reverse node y picks y itself as its target, its rank-0 edge barely moves it,
// and the almost unchanged key keeps that chain at the head of the queue. Without g the key
// falls as exploitation advances along the reverse tree, so hard is solved in far fewer
// iterations: 6 of these 6 seeds within 1500 iterations against 1 of 6 (same update rule).
TEST(BidirectionalSearch, ExploitationAdvancesAlongTheReverseTreeInsteadOfHovering) {
  int solved_d_h = 0, solved_g_d_h = 0, solved_default = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    solved_d_h += plan("bboe", "hard", seed, 1500, {{"queue_key", "d_h"}, {"queue_update", "radius"}}).solution.solved;
    solved_g_d_h += plan("bboe", "hard", seed, 1500, kLandedQueue).solution.solved;
    solved_default += plan("bboe", "hard", seed, 1500).solution.solved;
  }
  EXPECT_GE(solved_d_h, 5);
  EXPECT_GE(solved_default, 5);
  EXPECT_LE(solved_g_d_h, 2);
}

TEST(BidirectionalSearch, QueueChoicesAreCheckedByName) {
  std::unique_ptr<Planner> planner = plannerRegistry().make("bboe");
  EXPECT_THROW(planner->params().set("queue_key", "g_h"), InputError);
  EXPECT_THROW(planner->params().set("queue_update", "all"), InputError);
  planner->params().set("queue_key", "g_d_h");
  EXPECT_EQ(planner->params().values()["queue_key"], "g_d_h");
}

}  // namespace
}  // namespace bboe
