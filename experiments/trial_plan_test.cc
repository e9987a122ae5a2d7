#include "experiments/trial_plan.h"

#include <gtest/gtest.h>

#include <set>

namespace bboe {
namespace {

Manifest twoByTwo() {
  Manifest m;
  m.name = "t";
  m.scenarios = {{"easy", "/x/easy.yaml", "", 0}, {"hard", "/x/hard.yaml", "", 0}};
  m.planners = {{"bboe", nlohmann::json::object(), "bboe"}, {"rrt", nlohmann::json::object(), "rrt"}};
  m.trials = 3;
  m.seed = 5;
  return m;
}

TEST(TrialPlan, EveryTrialHasAUniqueKeyAndSeed) {
  const std::vector<TrialSpec> trials = enumerateTrials(twoByTwo());
  ASSERT_EQ(trials.size(), 12u);
  std::set<std::string> keys;
  std::set<std::uint64_t> seeds;
  for (const TrialSpec& t : trials) {
    keys.insert(t.key);
    seeds.insert(t.seed);
  }
  EXPECT_EQ(keys.size(), 12u);
  EXPECT_EQ(seeds.size(), 12u);
  EXPECT_EQ(trials[4].key, "easy/rrt/1");
}

TEST(TrialPlan, SeedsDependOnLabelsNotPositions) {
  Manifest reordered = twoByTwo();
  std::swap(reordered.scenarios[0], reordered.scenarios[1]);
  std::swap(reordered.planners[0], reordered.planners[1]);
  std::map<std::string, std::uint64_t> by_key;
  for (const TrialSpec& t : enumerateTrials(twoByTwo())) by_key[t.key] = t.seed;
  for (const TrialSpec& t : enumerateTrials(reordered)) EXPECT_EQ(by_key.at(t.key), t.seed) << t.key;
  EXPECT_EQ(trialSeed(5, "easy", "rrt", 1), by_key.at("easy/rrt/1"));
  EXPECT_NE(trialSeed(6, "easy", "rrt", 1), trialSeed(5, "easy", "rrt", 1));
}

TEST(TrialPlan, FileStemsAreSafe) {
  EXPECT_EQ(trialFileStem("easy/bboe[N=500,k_bias=0.85]/3"), "easy__bboe_N=500,k_bias=0.85___3");
  EXPECT_EQ(trialFileStem("a b/c"), "a_b__c");
}


TEST(TrialPlan, TrialsRunInAnInterleavedOrderFixedByTheSeed) {
  Manifest m = twoByTwo();
  m.scenarios.push_back({"medium", "/x/medium.yaml", "", 0});
  m.scenarios.push_back({"very_hard", "/x/very_hard.yaml", "", 0});
  m.planners.push_back({"gbrrt", nlohmann::json::object(), "gbrrt"});
  m.trials = 10;
  const std::vector<TrialSpec> blocked = enumerateTrials(m);
  const std::vector<TrialSpec> order = interleaved(blocked, m.seed);
  ASSERT_EQ(order.size(), 120u);
  std::multiset<std::string> before, after;
  for (const TrialSpec& t : blocked) before.insert(t.key);
  for (const TrialSpec& t : order) after.insert(t.key);
  EXPECT_EQ(before, after);  // a permutation
  std::vector<std::string> keys, again;
  for (const TrialSpec& t : order) keys.push_back(t.key);
  for (const TrialSpec& t : interleaved(blocked, m.seed)) again.push_back(t.key);
  EXPECT_EQ(keys, again);  // fixed by the seed
  // In enumeration order 108 of 119 neighbours share scenario and planner; interleaved, few do.
  int same_block = 0;
  for (std::size_t i = 1; i < order.size(); ++i) {
    same_block += order[i].scenario_index == order[i - 1].scenario_index && order[i].config_index == order[i - 1].config_index;
  }
  EXPECT_LT(same_block, 30);
  std::vector<std::string> other;
  for (const TrialSpec& t : interleaved(blocked, m.seed + 1)) other.push_back(t.key);
  EXPECT_NE(keys, other);
}

}  // namespace
}  // namespace bboe
