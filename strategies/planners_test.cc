// The named planners on the shipped `easy` scenario: success (never time) and validation.
#include <gtest/gtest.h>

#include <set>

#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/default_bundle.h"
#include "framework/core/input_error.h"
#include "framework/core/random.h"
#include "strategies/registries.h"
#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"
#include "strategies/bundle_extender.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const Scenario& easy() {
  static const Scenario scenario = loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/easy.yaml", systemRegistry());
  return scenario;
}

PlanResult plan(const std::string& name, std::uint64_t seed, const Termination& termination) {
  std::unique_ptr<Planner> planner = plannerRegistry().make(name);
  PlanningProblem problem;
  problem.scenario = &easy();
  problem.seed = seed;
  return planner->solve(problem, termination);
}

class SolvesEasy : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

// Success must not depend on the machine's speed (a sanitizer build runs ~10x slower), so the
// budget that binds is iterations; release builds finish every seed in well under 10 s.
constexpr std::uint64_t kIterationBudget = 200000;

TEST_P(SolvesEasy, EverySeedSolvesAndValidates) {
  const auto& [name, seeds] = GetParam();
  for (int seed = 1; seed <= seeds; ++seed) {
    const PlanResult result = plan(name, seed, Termination(600.0, kIterationBudget));
    ASSERT_TRUE(result.solution.solved) << name << " seed " << seed;
    const ValidationReport report = validateSolution(easy(), result.solution);
    EXPECT_TRUE(report.valid) << name << " seed " << seed << ": " << report.verdict;
    EXPECT_NEAR(report.recomputed_cost, result.solution.cost, 1e-6 * std::max(1.0, result.solution.cost));
  }
}

// The issues ask bboe and bboe_uni for seeds 1..20, every baseline and OMPL peer for 1..10.
INSTANTIATE_TEST_SUITE_P(Planners, SolvesEasy,
                         ::testing::Values(std::make_tuple("bboe", 20), std::make_tuple("bboe_uni", 20), std::make_tuple("bboe_directed", 20), std::make_tuple("bboe_official", 20),
                                           std::make_tuple("bboe_table", 20), std::make_tuple("bboe_fast", 20),
                                           std::make_tuple("gbrrt", 10), std::make_tuple("rrt", 10), std::make_tuple("rrt_star", 10),
                                           std::make_tuple("gbrrt_eb", 10), std::make_tuple("rrt_eb", 10), std::make_tuple("sst", 10),
                                           std::make_tuple("sst_eb", 10), std::make_tuple("db_rrt", 10)),
                         [](const auto& info) { return std::get<0>(info.param); });

#ifdef BBOE_HAVE_OMPL
// One process seeds OMPL once (strategies/ompl/ompl_seed.h): later runs continue its stream,
// so these runs are reproducible for a fixed test order.
INSTANTIATE_TEST_SUITE_P(OmplPeers, SolvesEasy,
                         ::testing::Values(std::make_tuple("ompl.rrt", 10), std::make_tuple("ompl.sst", 10),
                                           std::make_tuple("ompl.kpiece1", 10), std::make_tuple("ompl.pdst", 10),
                                           std::make_tuple("ompl.est", 10)),
                         [](const auto& info) {
                           std::string name = std::get<0>(info.param);
                           return name.replace(name.find('.'), 1, "_");
                         });
#endif

// The official unicycle on the official easy tier: every planner moves only by the 190 actions
// of its action set, 1 s each (the Monte-Carlo ones draw them; the bundle ones take the
// default bundle, which is that set), and every solution validates.
TEST(OfficialUnicycle, PlannersUseOnlyTheActionSetAndValidate) {
  static const Scenario world =
      loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/official/tiers/easy_15795.yaml", systemRegistry());
  const ActionGrid& grid = world.system->actionGrid();
  ASSERT_EQ(actionCount(grid), 190u);
  for (const std::string name : {"bboe", "bboe_official", "gbrrt", "rrt", "boe", "boe_official", "gbrrt_eb", "rrt_eb", "sst", "sst_eb", "db_rrt"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      std::unique_ptr<Planner> planner = plannerRegistry().make(name);
      PlanningProblem problem;
      problem.scenario = &world;
      problem.seed = seed;
      const PlanResult result = planner->solve(problem, Termination(600.0, kIterationBudget));
      ASSERT_TRUE(result.solution.solved) << name << " seed " << seed;
      EXPECT_TRUE(validateSolution(world, result.solution).valid) << name << " seed " << seed;
      for (const Segment& segment : result.solution.segments) {
        EXPECT_NEAR(segment.duration, 1.0, 1e-9) << name;
        bool in_set = false;
        for (std::size_t a = 0; a < actionCount(grid) && !in_set; ++a) in_set = actionOf(grid, a) == segment.control;
        EXPECT_TRUE(in_set) << name << " seed " << seed << ": (" << segment.control.transpose() << ") is not an action";
      }
    }
  }
}

// The -EB planners move only by (control, duration) pairs of bundle edges; on the unicycle the
// edges drawn are near the node's (v, w), so the drawn start velocities come from the bundle too.
TEST(BundleDrawnMonteCarlo, EverySegmentIsABundleEdgesControlAndDuration) {
  for (const std::string scenario_file : {"easy.yaml", "unicycle.yaml"}) {
    const Scenario scenario = loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/" + scenario_file, systemRegistry());
    const EdgeBundle& bundle = defaultBundle(*scenario.system);
    for (const std::string name : {"rrt_eb", "gbrrt_eb", "sst_eb"}) {
      std::unique_ptr<Planner> planner = plannerRegistry().make(name);
      PlanningProblem problem;
      problem.scenario = &scenario;
      problem.seed = 4;
      const PlanResult result = planner->solve(problem, Termination(600.0, kIterationBudget));
      ASSERT_TRUE(result.solution.solved) << name << " on " << scenario_file;
      EXPECT_TRUE(validateSolution(scenario, result.solution).valid) << name << " on " << scenario_file;
      for (const Segment& segment : result.solution.segments) {
        bool from_bundle = false;
        for (std::size_t e = 0; e < bundle.size() && !from_bundle; ++e) {
          from_bundle = bundle.control(e) == segment.control &&
                        std::abs(bundle.steps(e) * scenario.system->dt() - segment.duration) < 1e-9;
        }
        EXPECT_TRUE(from_bundle) << name << " on " << scenario_file << ": (" << segment.control.transpose() << ") for "
                                 << segment.duration << " s is no bundle edge";
      }
    }
  }
}

// bboe_official's reverse tree keeps the closest of M random edges instead of ranking them, and
// its forward tree marks every tried edge; bboe ranks in both trees.
TEST(BboeOfficial, ReverseTreeDrawsInsteadOfRankingAndTriedEdgesAreMarked) {
  std::unique_ptr<Planner> official = plannerRegistry().make("bboe_official");
  EXPECT_EQ(official->params().values()["skip_tried"], true);
  EXPECT_EQ(official->params().values()["pop_once"], true);
  EXPECT_EQ(plannerRegistry().make("bboe")->params().values()["skip_tried"], false);
  std::uint64_t official_reverse_ranked = 0, official_forward_ranked = 0, bboe_reverse_ranked = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlanResult o = plan("bboe_official", seed, Termination(600.0, kIterationBudget));
    const PlanResult b = plan("bboe", seed, Termination(600.0, kIterationBudget));
    ASSERT_TRUE(o.solution.solved && b.solution.solved);
    official_reverse_ranked += o.statistics.rank0_tries_by_role[3];
    official_forward_ranked += o.statistics.rank0_tries_by_role[0] + o.statistics.rank0_tries_by_role[1];
    bboe_reverse_ranked += b.statistics.rank0_tries_by_role[3];
  }
  EXPECT_EQ(official_reverse_ranked, 0u);
  EXPECT_GT(official_forward_ranked, 0u);
  EXPECT_GT(bboe_reverse_ranked, 0u);
}

// Db-RRT's spacing rule: new states closer than min_spacing to a node are dropped, so the
// tree holds fewer nodes per iteration; every solution still validates.
TEST(DbRrt, MinSpacingThinsTheTree) {
  double spaced = 0.0, dense = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (const bool with_spacing : {true, false}) {
      std::unique_ptr<Planner> planner = plannerRegistry().make("db_rrt");
      planner->params().set("min_spacing", with_spacing ? "0.5" : "0");
      PlanningProblem problem;
      problem.scenario = &easy();
      problem.seed = seed;
      const PlanResult r = planner->solve(problem, Termination(600.0, kIterationBudget));
      ASSERT_TRUE(r.solution.solved) << seed;
      EXPECT_TRUE(validateSolution(easy(), r.solution).valid) << seed;
      (with_spacing ? spaced : dense) += static_cast<double>(r.statistics.forward_tree_size) / r.statistics.iterations;
    }
  }
  EXPECT_LT(spaced, 0.8 * dense);
}

// The official BoE is a best-first search over full expansions: on the shipped easy scenario
// (with a 300-edge bundle, since every expansion propagates the whole bundle) it solves every
// seed, and its paths are shorter than RRT's, as the official logs' BoE costs are the lowest.
TEST(BoeOfficial, BestFirstSolvesEasyWithShorterPathsThanRrt) {
  const EdgeBundle bundle = generateBundle(*easy().system, {300, 5});
  double best_first = 0.0, rrt = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    PlanningProblem problem;
    problem.scenario = &easy();
    problem.seed = seed;
    problem.bundle = &bundle;
    const PlanResult b = plannerRegistry().make("boe_official")->solve(problem, Termination(600.0, kIterationBudget));
    ASSERT_TRUE(b.solution.solved) << "seed " << seed;
    EXPECT_TRUE(validateSolution(easy(), b.solution).valid) << "seed " << seed;
    best_first += b.solution.cost;
    rrt += plan("rrt", seed, Termination(600.0, kIterationBudget)).solution.cost;
  }
  EXPECT_LT(best_first, 0.95 * rrt);
}

TEST(Planners, SameSeedSameAnswer) {
  for (const std::string name : {"bboe", "gbrrt"}) {
    const PlanResult a = plan(name, 7, Termination(60.0, 400));
    const PlanResult b = plan(name, 7, Termination(60.0, 400));
    EXPECT_EQ(a.statistics.iterations, b.statistics.iterations) << name;
    EXPECT_EQ(a.statistics.propagation_attempts, b.statistics.propagation_attempts) << name;
    EXPECT_EQ(a.statistics.forward_tree_size, b.statistics.forward_tree_size) << name;
    EXPECT_EQ(a.solution.solved, b.solution.solved) << name;
    ASSERT_EQ(a.solution.segments.size(), b.solution.segments.size()) << name;
    for (std::size_t i = 0; i < a.solution.segments.size(); ++i) EXPECT_EQ(a.solution.segments[i].end, b.solution.segments[i].end);
  }
}

TEST(Planners, ResultsRecordEveryDeclaredParameter) {
  const PlanResult r = plan("bboe", 1, Termination(10.0));
  for (const char* key : {"k_bias", "N", "theta", "gamma", "delta_hr", "p_exploit", "bundle"})
    EXPECT_TRUE(r.solution.planner_params.contains(key)) << key;
  EXPECT_EQ(r.solution.planner_params["k_bias"], 0.85);
  EXPECT_EQ(r.solution.planner_params["N"], 500);
}

TEST(Planners, UnsolvableBudgetReportsUnsolved) {
  const PlanResult r = plan("bboe", 1, Termination(10.0, 1));
  EXPECT_FALSE(r.solution.solved);
  EXPECT_EQ(r.statistics.iterations, 1u);
}

TEST(KBias, OneNeverPicksRandomZeroAlways) {
  Rng rng(3);
  int biased_at_one = 0, biased_at_zero = 0, biased_at_085 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    biased_at_one += drawBiased(1.0, rng);
    biased_at_zero += drawBiased(0.0, rng);
    biased_at_085 += drawBiased(0.85, rng);
  }
  EXPECT_EQ(biased_at_one, n);
  EXPECT_EQ(biased_at_zero, 0);
  EXPECT_NEAR(biased_at_085 / double(n), 0.85, 0.01);
}

}  // namespace
}  // namespace bboe

namespace bboe {
namespace {

std::set<std::string> declared(const std::string& planner) {
  const std::unique_ptr<Planner> instance = plannerRegistry().make(planner);
  std::set<std::string> names;
  for (const ParamSpec& spec : instance->params().specs()) names.insert(spec.name);
  return names;
}

// A planner declares only the parameters its strategies read (issue 15: K on bboe, k_bias, N
// or K on boe were accepted and did nothing).
TEST(PlannerParams, EachPlannerDeclaresOnlyWhatItReads) {
  const std::set<std::string> bboe = declared("bboe");
  EXPECT_TRUE(bboe.count("k_bias") && bboe.count("N") && bboe.count("M") && bboe.count("theta"));
  EXPECT_FALSE(bboe.count("K"));
  const std::set<std::string> boe = declared("boe");
  EXPECT_FALSE(boe.count("k_bias") || boe.count("N") || boe.count("M") || boe.count("K"));
  const std::set<std::string> no_strategy = declared("bboe_no_strategy");
  EXPECT_TRUE(no_strategy.count("K"));
  EXPECT_FALSE(no_strategy.count("k_bias") || no_strategy.count("N"));
  EXPECT_TRUE(declared("db_rrt").count("N"));
  EXPECT_FALSE(declared("rrt").count("theta"));
  EXPECT_THROW(plannerRegistry().make("boe")->params().set("k_bias", std::string("0.5")), InputError);
}

// Whether theta matters depends on the system: refused at plan time on an all-pose system.
TEST(PlannerParams, ThetaSetForAnAllPoseSystemIsRefusedAtPlanTime) {
  const auto diff_drive = systemRegistry().makeDefault("diff_drive");
  const auto unicycle = systemRegistry().makeDefault("unicycle");
  for (const char* name : {"bboe", "gbrrt_eb", "bboe+connect"}) {
    std::unique_ptr<Planner> planner = plannerRegistry().make(name);
    EXPECT_NO_THROW(planner->checkParams(*diff_drive)) << name;  // the default is no user setting
    planner->params().set("theta", std::string("0.2"), "m.yaml");
    try {
      planner->checkParams(*diff_drive);
      ADD_FAILURE() << name << ": theta accepted on diff_drive";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "m.yaml") << name;
      EXPECT_EQ(e.field(), "theta") << name;
    }
    EXPECT_NO_THROW(planner->checkParams(*unicycle)) << name;
  }
}

}  // namespace
}  // namespace bboe
