// `bboe merge DIR` and `bboe slurm MANIFEST --out DIR --shards N`: sweeps spread over a cluster,
// one shard per SLURM array task (`bboe sweep --shard I/N`), merged into DIR/results.db.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli/cli_context.h"
#include "experiments/manifest.h"
#include "experiments/process_runner.h"
#include "experiments/shard_merge.h"
#include "experiments/slurm_job.h"
#include "strategies/plugins.h"
#include "framework/core/input_error.h"

namespace bboe {

namespace {

struct ClusterArguments {
  std::string manifest;
  std::string out;
  std::string only;
  bool submit = false;
  SlurmJobOptions job;
};

int runMerge(const std::string& dir) {
  const MergeReport report = mergeShards(dir);
  std::vector<std::string> incomplete, crashed;
  for (const ShardState& s : report.shards) {
    if (s.finished < s.planned) incomplete.push_back(fmt::format("{} ({} of {} trials)", s.index, s.finished, s.planned));
    if (s.crashed > 0) crashed.push_back(fmt::format("{} ({} trials)", s.index, s.crashed));
  }
  fmt::print("merged {} of {} shards into {}/results.db: {} runs ({} new)\n", report.shards.size(), report.shard_count, dir,
             report.runs, report.added);
  if (!report.missing.empty()) fmt::print("missing shards: {}\n", fmt::join(report.missing, ","));
  if (!incomplete.empty()) fmt::print("incomplete shards: {}\n", fmt::join(incomplete, ", "));
  if (!crashed.empty()) fmt::print("shards with crashed trials: {}\n", fmt::join(crashed, ", "));
  if (!report.complete()) {
    std::vector<int> redo = report.missing;
    for (const ShardState& s : report.shards) {
      if (s.finished < s.planned) redo.push_back(s.index);
    }
    std::sort(redo.begin(), redo.end());
    fmt::print("resubmit them: bboe slurm MANIFEST --out {} --shards {} --only {} --submit\n", dir, report.shard_count,
               fmt::join(redo, ","));
  }
  return report.complete() ? 0 : 1;
}

int runSlurm(ClusterArguments& args) {
  const Manifest manifest = loadManifest(args.manifest);  // a bad manifest stops here, not in every task
  SlurmJobOptions& job = args.job;
  if (job.shards < 1) throw InputError("bboe slurm", "--shards", "expected at least 1");
  if (job.cpus_per_task < 1) throw InputError("bboe slurm", "--cpus-per-task", "expected at least 1");
  job.bboe = currentExecutable();
  job.plugins = loadedPlugins();
  job.manifest = std::filesystem::absolute(args.manifest).string();
  job.out = std::filesystem::absolute(args.out).string();
  job.name = manifest.name;
  if (!args.only.empty()) job.only = parseShardList(args.only, job.shards, "bboe slurm");
  const SubmittedJobs jobs = writeSlurmJobs(job, args.submit);
  fmt::print("wrote {0}/slurm/sweep.sbatch ({1} tasks) and {0}/slurm/merge.sbatch\n", job.out,
             job.only.empty() ? job.shards : static_cast<int>(job.only.size()));
  if (args.submit) {
    fmt::print("submitted array job {} and merge job {} (after it succeeds)\n", jobs.array_job, jobs.merge_job);
  } else {
    fmt::print("submit: jobid=$(sbatch --parsable {0}/slurm/sweep.sbatch) && sbatch --dependency=afterok:$jobid {0}/slurm/merge.sbatch\n",
               job.out);
  }
  return 0;
}

}  // namespace

void addClusterCommands(CLI::App& app, CliContext& ctx) {
  auto args = std::make_shared<ClusterArguments>();

  CLI::App* merge = app.add_subcommand("merge", "Merge the shard databases DIR/shards/*.db into DIR/results.db (idempotent)");
  merge->add_option("dir", args->out, "Results folder of `bboe sweep --shard` or `bboe slurm`")->required();
  merge->callback(guarded(ctx, [args] { return runMerge(args->out); }));

  CLI::App* slurm = app.add_subcommand("slurm", "Write (and --submit) a SLURM job array running a manifest's sweep in shards, then a merge");
  slurm->add_option("manifest", args->manifest, "Experiment manifest YAML")->required();
  slurm->add_option("--out", args->out, "Results folder (shared by every task)")->required();
  slurm->add_option("--shards", args->job.shards, "Array tasks, one shard each")->required();
  slurm->add_option("--partition", args->job.partition, "SLURM partition");
  slurm->add_option("--time", args->job.time_limit, "Time limit per task, HH:MM:SS");
  slurm->add_option("--cpus-per-task", args->job.cpus_per_task, "CPUs per task, passed to bboe as --threads")->capture_default_str();
  slurm->add_option("--only", args->only, "Submit just these shards, e.g. 3,7 (to resubmit failed ones)");
  slurm->add_flag("--submit", args->submit, "Submit with sbatch and print the job ids");
  slurm->callback(guarded(ctx, [args] { return runSlurm(*args); }));
}

}  // namespace bboe
