// The registries extended at run time, as a program or a plug-in extends them: a strategy with a
// parameter of its own, and a planner built from it, an extender and a directionality.
#include <gtest/gtest.h>

#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"
#include "examples/custom_strategy/best_few.h"
#include "strategies/bundle_extender.h"
#include "strategies/registries.h"

namespace bboe {
namespace {

// The example plug-in's strategy and planner (examples/custom_strategy), registered as a
// program registers them.
void registerBestFew() {
  if (!edgeSelectionRegistry().find("best_few")) best_few::registerBestFew();
}

TEST(Registries, ARegisteredStrategyDeclaresItsParameterAndSolvesEasy) {
  registerBestFew();
  std::unique_ptr<Planner> planner = plannerRegistry().make("bboe_best_few");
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
    EXPECT_NE(std::string(e.what()).find("best_few"), std::string::npos) << e.what();
  }
}

TEST(Registries, StrategiesOfOnePlannerMustDeclareASharedParameterAlike) {
  if (!edgeSelectionRegistry().find("test_other_n")) {
    StrategyParam other_n = kSkipN;
    other_n.max = 10;
    edgeSelectionRegistry().add({"test_other_n", "declares N with another range", {other_n},
                                 [](const SelectionOptions& o) { return makeEdgeSelection("biased_skip_n", o); }});
  }
  const BundleRoles roles{.explore = "test_other_n", .exploit = "biased_skip_n", .exploit_alternative = "biased_skip_n", .random = "random_single"};
  EXPECT_THROW(directionality("unidirectional").make("clash", makeBundleExtenderFactory(roles)), std::logic_error);
}

}  // namespace
}  // namespace bboe
