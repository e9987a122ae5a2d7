#include "experiments/manifest.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "framework/core/input_error.h"

namespace bboe {
namespace {

const std::string kDir = std::string(BBOE_SOURCE_DIR) + "/experiments";

Manifest parse(const std::string& text) { return parseManifest(text, "m.yaml", kDir); }

// A valid manifest with `replace` substituted for the line starting with `key`.
std::string withLine(const std::string& key, const std::string& replacement) {
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"name", "name: test"},
      {"scenarios", "scenarios: [scenarios/easy.yaml]"},
      {"planners", "planners: [{name: bboe, params: {k_bias: [0.75, 0.85]}}]"},
      {"trials", "trials: 2"},
      {"time_limit_s", "time_limit_s: 1.5"},
      {"seed", "seed: 7"},
  };
  std::string text;
  for (const auto& [k, line] : lines) text += (k == key ? replacement : line) + "\n";
  return text;
}

void expectError(const std::string& text, const std::string& field, const std::string& message_part = "") {
  try {
    parse(text);
    FAIL() << "no error for field " << field << " in:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "m.yaml");
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

TEST(Manifest, ParsesAGridOfParameters) {
  const Manifest m = parse(withLine("planners", "planners: [{name: bboe, params: {k_bias: [0.75, 0.95], N: [100, 500]}}, {name: rrt}]"));
  EXPECT_EQ(m.name, "test");
  ASSERT_EQ(m.scenarios.size(), 1u);
  EXPECT_EQ(m.scenarios[0].label, "easy");
  EXPECT_EQ(m.scenarios[0].path, kDir + "/scenarios/easy.yaml");
  ASSERT_EQ(m.planners.size(), 5u);
  EXPECT_EQ(m.planners[0].label, "bboe[N=100,k_bias=0.75]");
  EXPECT_EQ(m.planners[1].label, "bboe[N=500,k_bias=0.75]");
  EXPECT_EQ(m.planners[3].label, "bboe[N=500,k_bias=0.95]");
  EXPECT_EQ(m.planners[3].params["N"], 500);
  EXPECT_EQ(m.planners[4].label, "rrt");
  EXPECT_EQ(m.trials, 2);
  EXPECT_DOUBLE_EQ(m.time_limit_s, 1.5);
  EXPECT_EQ(m.seed, 7u);
  EXPECT_EQ(m.trialCount(), 10u);
}

// Inputs the fuzzers crashed on (tests/data/fuzz_regressions/): refused with one InputError.
TEST(FuzzRegressions, ManifestsTheFuzzerCrashedOnAreRefused) {
  for (const char* name : {"manifest-invalid-node.yaml", "manifest-name-too-long.yaml"}) {
    EXPECT_THROW(loadManifest(std::string(BBOE_SOURCE_DIR) + "/tests/data/fuzz_regressions/" + name), InputError) << name;
  }
}

// Every manifest shipped in experiments/ loads, the smoothing ones with their options.
TEST(Manifest, EveryShippedManifestLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(BBOE_SOURCE_DIR) + "/experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadManifest(entry.path().string())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 10);
  const Manifest shortcut = loadManifest(std::string(BBOE_SOURCE_DIR) + "/experiments/smoothing_shortcut.yaml");
  ASSERT_TRUE(shortcut.smooth);
  EXPECT_TRUE(shortcut.smooth->shortcut);
}

TEST(Manifest, SmoothIsOffUnlessAsked) {
  EXPECT_FALSE(parse(withLine("seed", "seed: 1")).smooth);
  EXPECT_TRUE(parse(withLine("seed", "seed: 1\nsmooth: true")).smooth);
  EXPECT_FALSE(parse(withLine("seed", "seed: 1\nsmooth: false")).smooth);
  const Manifest shortcut = parse(withLine("seed", "seed: 1\nsmooth: {shortcut: true, shortcut_time: 0.2}"));
  ASSERT_TRUE(shortcut.smooth);
  EXPECT_TRUE(shortcut.smooth->shortcut);
  EXPECT_DOUBLE_EQ(shortcut.smooth->shortcuts.time_budget_s, 0.2);
  EXPECT_TRUE(shortcut.smooth->refine);
  EXPECT_NE(shortcut.hash(), parse(withLine("seed", "seed: 1\nsmooth: true")).hash());
  EXPECT_EQ(parse(withLine("seed", "seed: 1")).hash(), parse(withLine("seed", "seed: 1\nsmooth: false")).hash());
}

TEST(Manifest, ExpandsRandomFamilies) {
  const Manifest m = parse(withLine("scenarios", "scenarios: [{random: {difficulty: hard, count: 3, seed: 4}}, scenarios/easy.yaml]"));
  ASSERT_EQ(m.scenarios.size(), 4u);
  EXPECT_EQ(m.scenarios[0].label, "random_hard_s4_00");
  EXPECT_EQ(m.scenarios[2].random_seed, 6u);
  EXPECT_TRUE(m.scenarios[2].isRandom());
  EXPECT_EQ(m.scenarios[3].label, "easy");
  const Manifest single = parse(withLine("scenarios", "scenarios: {random: {difficulty: easy, count: 2, seed: 1}}"));
  EXPECT_EQ(single.scenarios.size(), 2u);
}

TEST(Manifest, AScenarioMayHaveItsOwnTrialCount) {
  const Manifest m = parse(withLine("scenarios", "scenarios: [{path: scenarios/hard.yaml, trials: 5}, scenarios/easy.yaml]"));
  ASSERT_EQ(m.scenarios.size(), 2u);
  EXPECT_EQ(m.scenarios[0].label, "hard");
  EXPECT_EQ(m.trialsOf(m.scenarios[0]), 5);
  EXPECT_EQ(m.trialsOf(m.scenarios[1]), 2);          // the manifest's trials
  EXPECT_EQ(m.trialCount(), (5u + 2u) * 2u);          // two k_bias configurations
  EXPECT_NE(m.hash(), parse(withLine("scenarios", "scenarios: [{path: scenarios/hard.yaml, trials: 6}, scenarios/easy.yaml]")).hash());
  // The map form with the manifest's own count is not the plain path: its trials are explicit.
  EXPECT_EQ(parse(withLine("scenarios", "scenarios: [scenarios/easy.yaml]")).canonical()["scenarios"][0].count("trials"), 0u);
}

// dynobench names several problems alike (unicycle1_v0/bugtrap_0, unicycle2_v0/bugtrap_0).
TEST(Manifest, AScenarioMayHaveItsOwnLabel) {
  const Manifest m = parse(withLine(
      "scenarios", "scenarios: [{path: scenarios/easy.yaml, label: easy_again}, scenarios/easy.yaml, {path: scenarios/hard.yaml, label: h, trials: 3}]"));
  ASSERT_EQ(m.scenarios.size(), 3u);
  EXPECT_EQ(m.scenarios[0].label, "easy_again");
  EXPECT_EQ(m.trialsOf(m.scenarios[0]), 2);
  EXPECT_EQ(m.scenarios[2].label, "h");
  EXPECT_EQ(m.trialsOf(m.scenarios[2]), 3);
  expectError(withLine("scenarios", "scenarios: [{path: scenarios/easy.yaml, label: easy}, scenarios/easy.yaml]"), "scenarios",
              "appears twice");
  expectError(withLine("scenarios", "scenarios: [{path: scenarios/easy.yaml, label: a/b}]"), "scenarios[0].label", "without slashes");
  expectError(withLine("scenarios", "scenarios: [{path: scenarios/easy.yaml}]"), "scenarios[0]", "give trials or label");
}

TEST(Manifest, HashIgnoresLayoutButNotContent) {
  const std::string base = withLine("", "");
  const Manifest a = parse(base);
  const Manifest b = parse("# a comment\nseed: 7\n" + withLine("seed", "") + "\n");
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_NE(a.hash(), parse(withLine("trials", "trials: 3")).hash());
  EXPECT_NE(a.hash(), parse(withLine("seed", "seed: 8")).hash());
}

TEST(Manifest, ShippedManifestsParse) {
  for (const char* name : {"quick", "main_results", "unicycle_car", "ablation_directionality_strategy", "ablation_n", "randomized",
                           "official_table2", "official_table2_car_with_trailer", "official_table2_treaded"}) {
    SCOPED_TRACE(name);
    const Manifest m = loadManifest(kDir + "/" + name + ".yaml");
    EXPECT_GT(m.trialCount(), 0u);
  }
}

TEST(ManifestErrors, SyntaxAndStructure) {
  expectError("name: [unclosed\n", "line 2, column 1", "YAML syntax error");
  expectError("- a list\n", "", "expected a map");
  expectError(withLine("name", ""), "name", "required key is missing");
  expectError(withLine("name", "name: test\nbogus: 1"), "bogus", "unknown key");
  expectError(withLine("scenarios", ""), "scenarios", "required key is missing");
  expectError(withLine("planners", ""), "planners", "required key is missing");
  expectError(withLine("trials", ""), "trials", "required key is missing");
  expectError(withLine("time_limit_s", ""), "time_limit_s", "required key is missing");
  expectError(withLine("seed", ""), "seed", "required key is missing");
}

TEST(ManifestErrors, Numbers) {
  expectError(withLine("trials", "trials: 0"), "trials", "whole number >= 1");
  expectError(withLine("trials", "trials: 2.5"), "trials", "whole number");
  expectError(withLine("trials", "trials: many"), "trials", "expected a number");
  expectError(withLine("time_limit_s", "time_limit_s: -1"), "time_limit_s", "must be positive");
  expectError(withLine("seed", "seed: -3"), "seed", "whole number >= 0");
  expectError(withLine("seed", "seed: 1\nmax_iterations: 0"), "max_iterations", "whole number >= 1");
  expectError(withLine("seed", "seed: 1\nsmooth: perhaps"), "smooth", "true or false");
  expectError(withLine("seed", "seed: 1\nsmooth: {shortcut: yes please}"), "smooth.shortcut", "true or false");
  expectError(withLine("seed", "seed: 1\nsmooth: {shortcut_time: -1}"), "smooth.shortcut_time", "positive");
  expectError(withLine("seed", "seed: 1\nsmooth: {shortcuts: true}"), "smooth.shortcuts", "unknown key");
}

TEST(ManifestErrors, Scenarios) {
  expectError(withLine("scenarios", "scenarios: [scenarios/nowhere.yaml]"), "scenarios[0]", "no such scenario file");
  expectError(withLine("scenarios", "scenarios: []"), "scenarios", "empty");
  expectError(withLine("scenarios", "scenarios: [scenarios/easy.yaml, scenarios/easy.yaml]"), "scenarios", "appears twice");
  expectError(withLine("scenarios", "scenarios: [{random: {difficulty: absurd, count: 1, seed: 1}}]"), "scenarios[0].random.difficulty",
              "unknown difficulty");
  expectError(withLine("scenarios", "scenarios: [{random: {difficulty: easy, count: 0, seed: 1}}]"), "scenarios[0].random.count",
              "whole number >= 1");
  expectError(withLine("scenarios", "scenarios: [{random: {difficulty: easy, count: 1}}]"), "scenarios[0].random.seed", "missing");
  expectError(withLine("scenarios", "scenarios: [{random: {difficulty: easy, count: 1, seed: 1, size: 3}}]"), "scenarios[0].random.size",
              "unknown key");
  expectError(withLine("scenarios", "scenarios: [{randum: {}}]"), "scenarios[0].randum", "unknown key");
  expectError(withLine("scenarios", "scenarios: [{path: scenarios/easy.yaml, trials: 0}]"), "scenarios[0].trials", "whole number >= 1");
  expectError(withLine("scenarios", "scenarios: [{trials: 3}]"), "scenarios[0].path", "missing");
  expectError(withLine("scenarios", "scenarios: [{path: scenarios/nowhere.yaml, trials: 3}]"), "scenarios[0].path", "no such scenario file");
}

TEST(ManifestErrors, Planners) {
  expectError(withLine("planners", "planners: []"), "planners", "empty");
  expectError(withLine("planners", "planners: [{name: warp_drive}]"), "planners[0].name", "unknown planner 'warp_drive'");
  expectError(withLine("planners", "planners: [{params: {k_bias: 0.5}}]"), "planners[0].name", "missing");
  expectError(withLine("planners", "planners: [{name: bboe, parms: {}}]"), "planners[0].parms", "unknown key");
  expectError(withLine("planners", "planners: [{name: rrt}, {name: bboe, params: {warp: 9}}]"), "planners[1].params.warp",
              "unknown parameter");
  expectError(withLine("planners", "planners: [{name: bboe, params: {k_bias: [0.5, 1.5]}}]"), "planners[0].params.k_bias[1]",
              "outside");
  expectError(withLine("planners", "planners: [{name: bboe, params: {N: 2.5}}]"), "planners[0].params.N", "expected a");
  expectError(withLine("planners", "planners: [{name: bboe, params: {k_bias: []}}]"), "planners[0].params.k_bias", "empty grid");
  expectError(withLine("planners", "planners: [{name: bboe, params: {k_bias: {a: 1}}}]"), "planners[0].params.k_bias",
              "expected a number or a boolean");
  expectError(withLine("planners", "planners: [{name: rrt}, {name: rrt}]"), "planners[1]", "appears twice");
}

}  // namespace
}  // namespace bboe
