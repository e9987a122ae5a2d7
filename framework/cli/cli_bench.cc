// `bboe bench`: the planners' speed table in one command, seeds run one after another on one
// thread (no competition between trials), every solution validated before it counts.
#include <fmt/core.h>

#include <algorithm>
#include <memory>

#include "framework/cli/cli_context.h"
#include "framework/core/input_error.h"
#include "framework/planning/planner_registry.h"
#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"

namespace bboe {
namespace {

struct BenchArguments {
  std::vector<std::string> scenarios;
  std::vector<std::string> planners = {"bboe"};
  int seeds = 20;
  double time_limit_s = 10.0;
};

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int runBench(const BenchArguments& args, const CliContext& ctx) {
  std::vector<Scenario> scenarios;
  for (const std::string& path : args.scenarios) scenarios.push_back(loadScenario(path, *ctx.systems));
  for (const std::string& name : args.planners) builtinPlanners().make(name);  // unknown names: exit 2 before any run
  fmt::print("| scenario | planner | success | median time (s) | max time (s) | median cost | nn | selection | propagation | collision |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Scenario& scenario : scenarios) {
    for (const std::string& name : args.planners) {
      std::vector<double> times, costs;
      PhaseTimes phases;
      double planning = 0.0;
      for (int seed = 1; seed <= args.seeds; ++seed) {
        std::unique_ptr<Planner> planner = builtinPlanners().make(name);
        PlanningProblem problem;
        problem.scenario = &scenario;
        problem.seed = static_cast<std::uint64_t>(seed);
        const PlanResult r = planner->solve(problem, Termination(args.time_limit_s));
        planning += r.solution.time_s;
        phases.nearest_neighbour_s += r.statistics.phases.nearest_neighbour_s;
        phases.selection_s += r.statistics.phases.selection_s;
        phases.propagation_s += r.statistics.phases.propagation_s;
        phases.collision_s += r.statistics.phases.collision_s;
        if (r.solution.solved && validateSolution(scenario, r.solution).valid) {
          times.push_back(r.statistics.time_to_first_solution_s);
          costs.push_back(r.solution.cost);
        }
      }
      // The phase columns are shares of all planning time (the rest: tree bookkeeping, ranking
      // inside strategies, queue work).
      const auto share = [&](double t) { return fmt::format("{:.0f} %", planning > 0 ? 100.0 * t / planning : 0.0); };
      fmt::print("| {} | {} | {}/{} | {:.3f} | {:.3f} | {:.1f} | {} | {} | {} | {} |\n", scenario.name, name, times.size(), args.seeds,
                 median(times), times.empty() ? -1.0 : *std::max_element(times.begin(), times.end()), median(costs),
                 share(phases.nearest_neighbour_s), share(phases.selection_s), share(phases.propagation_s),
                 share(phases.collision_s));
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
  cmd->add_option("--seeds", args->seeds, "Seeds 1..N per planner and scenario")->check(CLI::PositiveNumber);
  cmd->add_option("--time-limit", args->time_limit_s, "Budget per run, seconds")->check(finitePositive());
  cmd->callback(guarded(ctx, [args, &ctx] { return runBench(*args, ctx); }));
}

}  // namespace bboe
