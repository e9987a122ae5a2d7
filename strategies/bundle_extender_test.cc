// The bundle extender's per-node memory of tried edges (skip_tried).
#include "strategies/bundle_extender.h"

#include <gtest/gtest.h>

#include <set>

#include "framework/bundle/bundle_generator.h"
#include "framework/scenario/scenario.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

struct ExtensionLog {
  std::uint64_t attempts = 0;
  int successes = 0;
  bool repeated_success = false;
};

// Expands the start node of `easy` 200 times toward random targets with a 60-edge bundle.
ExtensionLog expandOneNodeRepeatedly(const std::string& skip_tried, const std::string& system_scenario) {
  const Scenario scenario = loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/" + system_scenario + ".yaml", systemRegistry());
  const EdgeBundle bundle = generateBundle(*scenario.system, {60, 3});
  std::unique_ptr<ExtenderFactory> factory = makeBundleExtenderFactory(
      {.explore = "biased_skip_n", .exploit = "biased_skip_n", .exploit_alternative = "random", .random = "random_single"});
  ParamSet params;
  factory->declareParams(params);
  params.set("skip_tried", skip_tried);
  params.set("N", "7");
  params.set("theta", "100");  // every edge is near, whatever the system
  PlanningProblem problem;
  problem.scenario = &scenario;
  problem.bundle = &bundle;
  std::unique_ptr<Extender> extender = factory->make(problem);
  Rng rng(11);
  PlannerStatistics stats;
  ExtensionLog log;
  std::set<std::pair<double, int>> seen;  // (first control component, steps): one per edge here
  for (int i = 0; i < 200; ++i) {
    State target = scenario.start;
    target[0] += rng.uniform(-3.0, 3.0);
    target[1] += rng.uniform(-3.0, 3.0);
    const auto e = extender->extend(scenario.start, 0, target, TreeDirection::kForward,
                                    i % 2 ? ExtendRole::kExplore : ExtendRole::kExploit, rng, stats);
    if (!e) continue;
    ++log.successes;
    log.repeated_success = log.repeated_success || !seen.insert({e->control[0], e->steps}).second;
  }
  log.attempts = stats.propagation_attempts;
  return log;
}

TEST(SkipTried, NeverRepropagatesAnEdgeFromTheSameNode) {
  for (const std::string scenario : {"easy", "unicycle"}) {
    const ExtensionLog log = expandOneNodeRepeatedly("true", scenario);
    EXPECT_LE(log.attempts, 60u) << scenario;  // each of the 60 edges at most once
    EXPECT_GT(log.successes, 0) << scenario;
    EXPECT_FALSE(log.repeated_success) << scenario;
  }
}

TEST(SkipTried, OffRetriesTheSameEdges) {
  const ExtensionLog log = expandOneNodeRepeatedly("false", "easy");
  EXPECT_GT(log.attempts, 60u);
  EXPECT_TRUE(log.repeated_success);
}

}  // namespace
}  // namespace bboe
