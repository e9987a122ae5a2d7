// `bboe bench`: the planners' speed table in one command, seeds run one after another on one
// thread (no competition between trials), every solution validated before it counts.
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "cli/cli_context.h"
#include "bboe/bboe.h"
#include "cli/planner_arguments.h"
#include "framework/bundle/bundle_identity_check.h"
#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"

namespace bboe {
namespace {

struct BenchArguments {
  std::vector<std::string> scenarios;
  std::vector<std::string> planners = {"bboe"};
  std::vector<std::string> params;
  std::string bundle;
  int seeds = 20;
  double time_limit_s = 10.0;
};

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "planner:key=value" applies to that planner only, "key=value" to every planner.
std::vector<std::string> paramsFor(const std::string& planner, const std::vector<std::string>& params) {
  std::vector<std::string> mine;
  for (const std::string& p : params) {
    const auto colon = p.find(':');
    const auto eq = p.find('=');
    if (colon != std::string::npos && colon < eq) {
      if (p.substr(0, colon) == planner) mine.push_back(p.substr(colon + 1));
    } else {
      mine.push_back(p);
    }
  }
  return mine;
}

int runBench(const BenchArguments& args, const CliContext& ctx) {
  std::vector<Scenario> scenarios;
  for (const std::string& path : args.scenarios) scenarios.push_back(loadScenario(path, *ctx.systems));
  // Bad names, or parameters unknown or doing nothing for a scenario's system: exit 2 before any run.
  for (const std::string& name : args.planners) {
    const std::unique_ptr<Planner> planner = makePlanner(name, paramAssignments(paramsFor(name, args.params)));
    for (const Scenario& scenario : scenarios) planner->checkParams(*scenario.system);
  }
  // The bundle is read (and checked against every scenario's system) before anything is printed.
  std::optional<EdgeBundle> bundle;
  if (!args.bundle.empty()) bundle.emplace(loadBundle(args.bundle, *scenarios.front().system));
  for (const Scenario& scenario : scenarios) {
    if (bundle) requireBundleMatches(bundle->identity(), *scenario.system, args.bundle);
  }
  fmt::print("| scenario | planner | success | median time (s) | max time (s) | median cost | median iterations | us / iteration | "
             "nn | selection | propagation | collision | rank-0 failures | max setup (s) |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Scenario& scenario : scenarios) {
    for (const std::string& name : args.planners) {
      PlanRequest request{.planner = name, .params = paramAssignments(paramsFor(name, args.params)), .time_limit_s = args.time_limit_s};
      if (bundle) {
        request.bundle = &*bundle;
        request.bundle_label = args.bundle;
      }
      std::vector<double> times, costs, iterations, setups;
      PhaseTimes phases;
      double planning = 0.0, all_iterations = 0.0, rank0_tries = 0.0, rank0_failures = 0.0;
      for (int seed = 1; seed <= args.seeds; ++seed) {
        request.seed = static_cast<std::uint64_t>(seed);
        const PlanOutcome outcome = plan(scenario, request);
        const PlanResult& r = outcome.result;
        const PlannerStatistics& st = r.statistics;
        planning += r.solution.time_s;
        all_iterations += static_cast<double>(st.iterations);
        iterations.push_back(static_cast<double>(st.iterations));
        setups.push_back(r.solution.setup_time_s);
        rank0_tries += static_cast<double>(st.first_rank_successes + st.rank0_failures);
        rank0_failures += static_cast<double>(st.rank0_failures);
        phases.nearest_neighbour_s += st.phases.nearest_neighbour_s;
        phases.selection_s += st.phases.selection_s;
        phases.propagation_s += st.phases.propagation_s;
        phases.collision_s += st.phases.collision_s;
        if (r.solution.solved && outcome.validation.valid) {
          times.push_back(st.time_to_first_solution_s);
          costs.push_back(r.solution.cost);
        }
      }
      // The phase columns are shares of all planning time (the rest: tree bookkeeping and queue
      // work). Time per iteration is all planning time over all iterations, solved or not.
      const auto share = [&](double t) { return fmt::format("{:.0f} %", planning > 0 ? 100.0 * t / planning : 0.0); };
      const std::string rank0 = rank0_tries > 0 ? fmt::format("{:.0f} %", 100.0 * rank0_failures / rank0_tries) : "-";
      fmt::print("| {} | {} | {}/{} | {:.3f} | {:.3f} | {:.1f} | {:.0f} | {:.1f} | {} | {} | {} | {} | {} | {:.3f} |\n", scenario.name, name,
                 times.size(), args.seeds, median(times), times.empty() ? -1.0 : *std::max_element(times.begin(), times.end()),
                 median(costs), median(iterations), all_iterations > 0 ? 1e6 * planning / all_iterations : 0.0,
                 share(phases.nearest_neighbour_s), share(phases.selection_s), share(phases.propagation_s),
                 share(phases.collision_s), rank0, *std::max_element(setups.begin(), setups.end()));
    }
  }
  return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, CliContext& ctx) {
  auto args = std::make_shared<BenchArguments>();
  CLI::App* cmd = app.add_subcommand("bench", "Median time, success and cost of planners over seeds 1..N, with the phase breakdown");
  cmd->add_option("scenarios", args->scenarios, "Scenario YAML files")->required();
  cmd->add_option("--planner", args->planners, "Planner names (repeatable; default bboe)");
  cmd->add_option("--param", args->params, "Parameter key=value for every planner, or planner:key=value for one (repeatable)");
  cmd->add_option("--bundle", args->bundle, "Bundle file (default: the system's cached default bundle)");
  cmd->add_option("--seeds", args->seeds, "Seeds 1..N per planner and scenario")->check(wholeNumberAtLeast(1));
  cmd->add_option("--time-limit", args->time_limit_s, "Budget per run, seconds")->check(finitePositive());
  cmd->callback(guarded(ctx, [args, &ctx] { return runBench(*args, ctx); }));
}

}  // namespace bboe
