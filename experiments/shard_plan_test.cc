#include "experiments/shard_plan.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "experiments/slurm_job.h"
#include "framework/core/input_error.h"

namespace bboe {
namespace {

Manifest manifestOf(int trials, int hard_trials) {
  Manifest m;
  m.name = "t";
  m.scenarios = {{"easy", "/x/easy.yaml", "", 0}, {"hard", "/x/hard.yaml", "", hard_trials}};
  m.planners = {{"bboe", nlohmann::json::object(), "bboe"}, {"rrt", nlohmann::json::object(), "rrt"},
                {"gbrrt", nlohmann::json::object(), "gbrrt"}};
  m.trials = trials;
  m.seed = 5;
  m.time_limit_s = 2.0;
  return m;
}

TEST(ShardPlan, EveryTrialRunsInExactlyOneShard) {
  const Manifest m = manifestOf(7, 3);  // 3 x 7 + 3 x 3 = 30 trials
  for (int count : {1, 2, 3, 4, 7, 31}) {
    std::map<std::string, int> owner;
    std::size_t smallest = 1000, largest = 0;
    for (int i = 0; i < count; ++i) {
      const std::vector<TrialSpec> trials = shardTrials(m, {i, count});
      smallest = std::min(smallest, trials.size());
      largest = std::max(largest, trials.size());
      for (const TrialSpec& t : trials) EXPECT_TRUE(owner.emplace(t.key, i).second) << t.key << " twice";
    }
    EXPECT_EQ(owner.size(), m.trialCount()) << count;
    // Every trial has the same budget here, so the loads differ by one trial's at most.
    EXPECT_LE(largest - smallest, 1u) << count;
  }
}

TEST(ShardPlan, TheSplitIsDeterministicAndKeepsEachTrialsSeed) {
  const Manifest m = manifestOf(5, 0);
  std::map<std::string, std::uint64_t> seeds;
  for (const TrialSpec& t : enumerateTrials(m)) seeds[t.key] = t.seed;
  const std::vector<TrialSpec> once = shardTrials(m, {2, 4});
  const std::vector<TrialSpec> again = shardTrials(m, {2, 4});
  ASSERT_EQ(once.size(), again.size());
  for (std::size_t i = 0; i < once.size(); ++i) {
    EXPECT_EQ(once[i].key, again[i].key);
    EXPECT_EQ(once[i].seed, seeds.at(once[i].key));
  }
}

TEST(ShardPlan, ShardSpecsAreCheckedWithOneLine) {
  EXPECT_EQ(parseShardSpec("3/4", "cli", "--shard").index, 3);
  EXPECT_EQ(parseShardSpec("3/4", "cli", "--shard").count, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4/5", ""}) {
    try {
      parseShardSpec(bad, "cli", "--shard");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

TEST(SlurmJob, TheArrayRunsOneShardPerTaskWithItsCpusAsThreads) {
  SlurmJobOptions o;
  o.bboe = "/opt/bboe/bin/bboe";
  o.manifest = "/data/m.yaml";
  o.out = "/data/out dir";
  o.name = "main";
  o.shards = 4;
  o.cpus_per_task = 3;
  o.partition = "short";
  o.time_limit = "01:00:00";
  const std::string script = sweepArrayScript(o);
  EXPECT_NE(script.find("#SBATCH --array=0-3\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=3\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=01:00:00\n"), std::string::npos) << script;
  EXPECT_NE(script.find("exec '/opt/bboe/bin/bboe' --threads \"${SLURM_CPUS_PER_TASK:-1}\" sweep '/data/m.yaml' --out "
                        "'/data/out dir' --shard \"${SLURM_ARRAY_TASK_ID}/4\""),
            std::string::npos)
      << script;
  EXPECT_NE(mergeScript(o).find("exec '/opt/bboe/bin/bboe' merge '/data/out dir'"), std::string::npos);
  o.only = parseShardList("3,1", 4, "cli");
  EXPECT_NE(sweepArrayScript(o).find("#SBATCH --array=3,1\n"), std::string::npos);
  EXPECT_THROW(parseShardList("4", 4, "cli"), InputError);
  EXPECT_THROW(parseShardList("1,,2", 4, "cli"), InputError);
}

}  // namespace
}  // namespace bboe
