#pragma once
// `bboe sweep`: runs every unfinished trial of a manifest in parallel (TBB, as many threads as
// the global --threads allows) into DIR/results.db and DIR/solutions/. Rerunning the same
// command after an interruption runs only what is missing.

#include <cstdio>
#include <optional>
#include <string>

#include "experiments/manifest.h"
#include "experiments/shard_plan.h"

namespace bboe {

class SystemRegistry;

struct SweepSummary {
  std::size_t total = 0;    // the manifest's (or the shard's) trials
  std::size_t ran = 0;      // run by this call
  std::size_t solved = 0;   // over all trials in the database
};

// With a shard, only its trials (shard_plan.h), into DIR/shards/I.db; solutions go to
// DIR/solutions/ either way (their names are unique per trial).
SweepSummary runSweep(const Manifest& manifest, const std::string& out_dir, const SystemRegistry& systems, std::FILE* progress,
                      const std::optional<ShardSpec>& shard = std::nullopt);

}  // namespace bboe
