#include "experiments/sweep.h"

#include <chrono>
#include <filesystem>
#include <mutex>
#include <utility>

#include "experiments/results_db.h"
#include "experiments/sweep_progress.h"
#include "experiments/trial_plan.h"
#include "experiments/trial_runner.h"
#include "framework/core/parallel_for.h"
#include "framework/core/directories.h"
#include "framework/scenario/random_scenario.h"
#include "framework/scenario/scenario.h"

namespace bboe {
namespace {

// Loaded up front, so a bad scenario stops the sweep before any trial runs.
std::vector<Scenario> loadScenarios(const Manifest& manifest, const SystemRegistry& systems) {
  std::vector<Scenario> scenarios;
  for (const ManifestScenario& s : manifest.scenarios) {
    scenarios.push_back(s.isRandom() ? generateRandomScenario(s.random_difficulty, s.random_seed, systems) : loadScenario(s.path, systems));
    scenarios.back().name = s.label;
  }
  return scenarios;
}

// Parameters that do nothing for a scenario's system stop the sweep before any trial runs.
void checkPlannerParams(const Manifest& manifest, const std::vector<Scenario>& scenarios) {
  for (const PlannerConfig& config : manifest.planners) {
    const std::unique_ptr<Planner> planner = makePlanner(config, manifest.source);
    for (const Scenario& scenario : scenarios) planner->checkParams(*scenario.system);
  }
}

}  // namespace

SweepSummary runSweep(const Manifest& manifest, const std::string& out_dir, const SystemRegistry& systems, std::FILE* progress_out,
                      const std::optional<ShardSpec>& shard) {
  const std::vector<Scenario> scenarios = loadScenarios(manifest, systems);
  checkPlannerParams(manifest, scenarios);
  const std::vector<TrialSpec> planned = shard ? shardTrials(manifest, *shard) : enumerateTrials(manifest);
  ResultsDatabase db(out_dir, shard);
  db.bindManifest(manifest, shard ? planned : std::vector<TrialSpec>{});
  const std::filesystem::path solutions_dir = std::filesystem::path(out_dir) / "solutions";
  createDirectories(solutions_dir);

  const std::set<std::string> finished = db.finishedKeys();
  std::vector<TrialSpec> pending;
  for (const TrialSpec& spec : planned) {
    if (finished.count(spec.key) == 0) pending.push_back(spec);
  }
  pending = interleaved(std::move(pending), manifest.seed);

  SweepProgress progress(progress_out, planned.size(), finished.size(), db.solvedCount());
  std::mutex record_mutex;  // one writer on the connection, one transaction at a time
  const auto start = std::chrono::steady_clock::now();
  // One trial per task: trials take seconds, so scheduling costs nothing and the threads stay busy.
  parallelFor(std::size_t{0}, pending.size(), [&](std::size_t i) {
    const TrialSpec& spec = pending[i];
    const TrialOutcome outcome = runTrial(scenarios[spec.scenario_index], manifest.planners[spec.config_index], spec, manifest);
    std::string solution_file;
    if (outcome.solution.solved) {
      // Written (atomically) before the run is committed: a committed run always has its file.
      solution_file = "solutions/" + trialFileStem(spec.key) + ".json";
      saveSolution(outcome.solution, (std::filesystem::path(out_dir) / solution_file).string());
    }
    const std::lock_guard<std::mutex> lock(record_mutex);
    db.record(outcome, solution_file);
    progress.trialFinished(outcome);
  }, std::size_t{1});
  db.addTotalTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  progress.finish();
  return {planned.size(), pending.size(), db.solvedCount()};
}

}  // namespace bboe
