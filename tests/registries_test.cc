// The registries extended at run time, as a program or a plug-in extends them: a strategy with a
// parameter of its own, and a planner built from it and a directionality.
#include <gtest/gtest.h>

#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"
#include "strategies/bundle_extender.h"
#include "strategies/registries.h"

namespace bboe {
namespace {

// Tries the `width` best-ranked edges, then gives up: a strategy only this test knows.
class BestFew final : public EdgeSelection {
 public:
  explicit BestFew(int width) : width_(width) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng&) const override {
    for (int rank = 0; rank < std::min(width_, candidates.size()); ++rank)
      if (auto e = candidates.tryEdge(candidates.ranked(rank).edge)) return e;
    return std::nullopt;
  }

 private:
  int width_;
};

const StrategyParam kWidth{"width", 8, 1, 1000, true, "best-ranked edges tried"};

void registerBestFew() {
  if (edgeSelectionRegistry().find("test_best_few")) return;
  edgeSelectionRegistry().add({"test_best_few", "the width best-ranked edges", {kWidth},
                               [](const SelectionOptions& o) { return std::make_unique<BestFew>(o.integer("width")); }});
  const BundleRoles roles{.explore = "test_best_few", .exploit = "test_best_few", .exploit_alternative = "random", .random = "random_single"};
  plannerRegistry().add({"test_best_few_planner", "bidirectional search with test_best_few", [roles] {
                           return directionality("bidirectional").make("test_best_few_planner", makeBundleExtenderFactory(roles));
                         }});
}

TEST(Registries, ARegisteredStrategyDeclaresItsParameterAndSolvesEasy) {
  registerBestFew();
  std::unique_ptr<Planner> planner = plannerRegistry().make("test_best_few_planner");
  // Its own parameter, with its range, beside the ones its roles' strategies read.
  ASSERT_TRUE(planner->params().has("width"));
  EXPECT_TRUE(planner->params().has("N"));  // read by "random"
  EXPECT_FALSE(planner->params().has("K"));
  EXPECT_THROW(planner->params().set("width", "0"), InputError);
  planner->params().set("width", "4");
  EXPECT_EQ(planner->params().values()["width"], 4);

  const Scenario easy = loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/easy.yaml", systemRegistry());
  PlanningProblem problem;
  problem.scenario = &easy;
  problem.seed = 3;
  const PlanResult result = planner->solve(problem, Termination(600.0, 200000));
  ASSERT_TRUE(result.solution.solved);
  EXPECT_TRUE(validateSolution(easy, result.solution).valid);
}

TEST(Registries, NamesAreUniqueAndUnknownOnesListTheKnown) {
  registerBestFew();
  EXPECT_THROW(plannerRegistry().add({"bboe", "again", nullptr}), std::invalid_argument);
  EXPECT_THROW(edgeSelectionRegistry().add({"biased_skip_n", "again", {}, nullptr}), std::invalid_argument);
  EXPECT_THROW(directionalityRegistry().add({"", "nameless", nullptr}), std::invalid_argument);
  SystemEntry again;
  again.name = "diff_drive";
  EXPECT_THROW(systemRegistry().add(again), std::invalid_argument);
  try {
    makeEdgeSelection("no_such_strategy", {});
    FAIL() << "an unknown strategy was made";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test_best_few"), std::string::npos) << e.what();
  }
}

TEST(Registries, StrategiesOfOnePlannerMustDeclareASharedParameterAlike) {
  if (!edgeSelectionRegistry().find("test_other_n")) {
    StrategyParam other_n = kSkipN;
    other_n.max = 10;
    edgeSelectionRegistry().add({"test_other_n", "declares N with another range", {other_n},
                                 [](const SelectionOptions& o) { return std::make_unique<BestFew>(o.integer("N")); }});
  }
  const BundleRoles roles{.explore = "test_other_n", .exploit = "biased_skip_n", .exploit_alternative = "biased_skip_n", .random = "random_single"};
  EXPECT_THROW(directionality("unidirectional").make("clash", makeBundleExtenderFactory(roles)), std::logic_error);
}

}  // namespace
}  // namespace bboe
