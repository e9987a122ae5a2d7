#pragma once
// Shards of a manifest's trials, for sweeps spread over a cluster (bboe sweep --shard I/N,
// bboe slurm): a deterministic split, balanced by each trial's expected cost (its budget), in
// which every trial belongs to exactly one shard.

#include <string>
#include <vector>

#include "experiments/manifest.h"
#include "experiments/trial_plan.h"

namespace bboe {

struct ShardSpec {
  int index = 0;  // 0-based, as SLURM_ARRAY_TASK_ID
  int count = 1;
};

// "I/N" with 0 <= I < N; throws InputError(source, field) otherwise.
ShardSpec parseShardSpec(const std::string& text, const std::string& source, const std::string& field);

// A trial's expected cost: its wall-clock budget in seconds.
double trialBudget(const Manifest& manifest, const TrialSpec& trial);

// Longest budget first (ties in manifest order), each to the least loaded shard (ties to the
// lowest index): shard loads then differ by at most one trial's budget. Returned in manifest
// order.
std::vector<TrialSpec> shardTrials(const Manifest& manifest, const ShardSpec& shard);

}  // namespace bboe
