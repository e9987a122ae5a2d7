#pragma once
// DIR/results.db: one sweep's results in OMPL's benchmark database schema (tables experiments,
// plannerConfigs, enums, runs, progress; one experiment per scenario), so that Planner Arena
// and ompl_benchmark_statistics.py users can open it, with our columns added to `runs` and a
// table `bboe_sweep` recording which manifest the folder belongs to.
//
// Every finished trial is one transaction (WAL journal), so a sweep killed at any moment
// leaves only whole trials behind; `runs.run_key` is UNIQUE, so none can be stored twice.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "experiments/manifest.h"
#include "experiments/shard_plan.h"
#include "experiments/sqlite_handle.h"
#include "experiments/trial_runner.h"

namespace bboe {

// A value the sweep recorded in a results or shard database's bboe_sweep table ("" when absent):
// manifest_hash, manifest_name, shard, ...
std::string sweepRecord(SqliteConnection& db, const std::string& key);

class ResultsDatabase {
 public:
  // Opens (creating when needed) DIR/results.db, or a shard's DIR/shards/I.db.
  explicit ResultsDatabase(const std::string& dir, const std::optional<ShardSpec>& shard = std::nullopt);

  // A new database records the manifest, its experiments and planner configurations, and for a
  // shard its index, count and planned trial keys (table bboe_shard_trials); an existing one
  // must hold the same manifest (by hash), else InputError(db, "manifest"), and the same shard,
  // else InputError(db, "shard").
  void bindManifest(const Manifest& manifest, const std::vector<TrialSpec>& planned = {});

  std::set<std::string> finishedKeys();
  std::size_t solvedCount();
  // `solution_file` is relative to DIR; empty when the trial has no solution.
  void record(const TrialOutcome& outcome, const std::string& solution_file);
  void addTotalTime(double seconds);

  const std::string& path() const { return connection_.path(); }

 private:
  void createSchema();
  void insertSetup(const Manifest& manifest, const std::vector<TrialSpec>& planned);
  std::map<std::string, std::int64_t> idsByName(const std::string& table);

  std::optional<ShardSpec> shard_;
  SqliteConnection connection_;
  std::map<std::size_t, std::int64_t> experiment_ids_;  // by scenario index
  std::map<std::size_t, std::int64_t> config_ids_;      // by configuration index
};

}  // namespace bboe
