// `bboe sweep`, `bboe export` and `bboe report`: the experiment workflow of issue 6.
#include <fmt/core.h>

#include <cstdio>
#include <optional>

#include "experiments/manifest.h"
#include "experiments/ompl_log_export.h"
#include "framework/core/input_error.h"
#include "experiments/report_runner.h"
#include "experiments/sweep.h"
#include "cli/cli_context.h"

namespace bboe {
namespace {

struct ExperimentArguments {
  std::string manifest;
  std::string results_dir;
  std::string out;
  std::string ompl_log;
  std::string dynobench_out;
  std::vector<std::string> report_dirs;
  std::string shard;
};

int runSweepCommand(const ExperimentArguments& args, const CliContext& ctx) {
  const Manifest manifest = loadManifest(args.manifest);
  std::optional<ShardSpec> shard;
  if (!args.shard.empty()) shard = parseShardSpec(args.shard, "bboe sweep", "--shard");
  const SweepSummary summary = runSweep(manifest, args.out, *ctx.systems, stdout, shard);
  const std::string db = shard ? fmt::format("{}/shards/{}.db", args.out, shard->index) : args.out + "/results.db";
  fmt::print("{}: {} trials ({} run now), {} solved; results in {}\n", manifest.name, summary.total, summary.ran, summary.solved, db);
  return 0;
}

int runExportCommand(const ExperimentArguments& args) {
  for (const std::string& file : exportOmplLogs(args.results_dir, args.ompl_log)) fmt::print("wrote {}\n", file);
  return 0;
}

}  // namespace

void addExperimentCommands(CLI::App& app, CliContext& ctx) {
  auto args = std::make_shared<ExperimentArguments>();

  CLI::App* sweep = app.add_subcommand("sweep", "Run a manifest's trials in parallel into DIR/results.db (resumes an interrupted sweep)");
  sweep->add_option("manifest", args->manifest, "Experiment manifest YAML (experiments/*.yaml)")->required();
  sweep->add_option("--out", args->out, "Results folder")->required();
  sweep->add_option("--shard", args->shard, "Run only shard I of N (0-based), into DIR/shards/I.db; see bboe merge");
  sweep->callback(guarded(ctx, [args, &ctx] { return runSweepCommand(*args, ctx); }));

  CLI::App* exporter = app.add_subcommand("export", "Write a sweep's results as OMPL benchmark logs, or a solution in dynobench's format");
  exporter->add_option("input", args->results_dir, "Results folder of `bboe sweep` (--ompl-log), or a solution file (--dynobench)")->required();
  CLI::Option* ompl = exporter->add_option("--ompl-log", args->ompl_log, "Log file (one per scenario when there are several)");
  CLI::Option* dynobench = exporter->add_option("--dynobench", args->dynobench_out,
                                                "dynobench trajectory YAML: states and actions at every dt, cost in seconds");
  ompl->excludes(dynobench);
  exporter->callback(guarded(ctx, [args, &ctx] {
    if (args->ompl_log.empty() && args->dynobench_out.empty()) {
      throw InputError("export", "--ompl-log", "give --ompl-log FILE (a sweep) or --dynobench FILE (a solution)");
    }
    return args->dynobench_out.empty() ? runExportCommand(*args) : exportDynobench(args->results_dir, args->dynobench_out, ctx);
  }));

  CLI::App* report = app.add_subcommand("report", "Figures, tables and the paper-claims check of a sweep (matplotlib)");
  report->add_option("dirs", args->report_dirs, "Results folders of `bboe sweep` (one report over all of them)")->required();
  report->add_option("--out", args->out, "Folder for the figures, tables and summary")->required();
  report->callback(guarded(ctx, [args] { return runReport(args->report_dirs, args->out); }));
}

}  // namespace bboe
