// `bboe smooth SCENARIO SOLUTION --out SMOOTHED.json [--shortcut]`: optional shortcuts, then
// time scaling so a robot with the model's acceleration limits can follow the path; exit 1
// (input written unchanged) when it cannot.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <memory>
#include <string>

#include "cli/cli_context.h"
#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "framework/smoothing/smoother.h"
#include "framework/smoothing/velocity_layout.h"
#include "framework/solution/solution.h"

namespace bboe {

namespace {

struct SmoothArguments {
  std::string scenario;
  std::string solution;
  std::string out;
  bool no_refine = false;
  SmoothingOptions options;
};

void printFigures(const SmoothingReport& r) {
  fmt::print("travel time: {:.2f} s -> {:.2f} s (time-optimal {:.3f} s, {} profile {:.3f} s)\n", r.travel_time_before,
             r.travel_time_after, r.time_optimal_travel_time, r.refined ? "refined" : "time-optimal",
             r.refined_travel_time);
  fmt::print("path length: {:.3f} m -> {:.3f} m\n", r.path_length_before, r.path_length_after);
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    fmt::print("peak acceleration of {}: {:.3f} -> {:.3f} (limit {:g})\n", r.channels[c],
               r.peak_acceleration_before[c], r.peak_acceleration_after[c], r.acceleration_limit[c]);
  }
}

}  // namespace

void addSmoothCommand(CLI::App& app, CliContext& ctx) {
  CLI::App* cmd = app.add_subcommand("smooth", "Shortcut (optional) and time-scale a solution to the model's limits");
  auto args = std::make_shared<SmoothArguments>();  // owned by the callback, which outlives this function
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("solution", args->solution, "Solution JSON file (bboe-solution/1) that passes bboe validate")
      ->required();
  cmd->add_option("--out", args->out, "Where to write the smoothed solution")->required();
  cmd->add_flag("--shortcut", args->options.shortcut, "Replace stretches of the path by shorter exact steers first");
  cmd->add_option("--shortcut-time", args->options.shortcuts.time_budget_s, "Shortcut time budget in seconds")
      ->capture_default_str();
  cmd->add_option("--shortcut-attempts", args->options.shortcuts.max_attempts, "Shortcut attempts at most")
      ->capture_default_str();
  cmd->add_option("--seed", args->options.shortcuts.seed, "Seed of the shortcut attempts")
      ->capture_default_str()
      ->check(wholeNumberAtLeast(0));
  cmd->add_flag("--no-refine", args->no_refine, "Keep the time-optimal profile (no Ceres jerk refinement)");
  cmd->add_option("--refine-iterations", args->options.refinement.max_iterations, "Ceres iterations of the refinement")
      ->capture_default_str();
  cmd->add_option("--max-time-increase", args->options.refinement.max_time_increase,
                  "Travel time the refinement may add, as a fraction of the time-optimal")
      ->capture_default_str();
  cmd->callback(guarded(ctx, [&ctx, args] {
    SmoothingOptions options = args->options;
    options.refine = !args->no_refine;
    options.check("bboe smooth");
    const Scenario scenario = loadScenario(args->scenario, *ctx.systems);
    if (!hasVelocityLayout(*scenario.system)) {
      throw InputError(args->scenario, "robots[0].type",
                       fmt::format("bboe smooth cannot retime system '{}': its velocities are not declared "
                                   "(SystemEntry::smoothing)", scenario.system->name()));
    }
    const SmoothingResult result = smoothSolution(scenario, loadSolution(args->solution), options);
    saveSolution(result.solution, args->out);
    const SmoothingReport& r = result.report;
    if (options.shortcut) fmt::print("{}\n", r.shortcut.message);
    fmt::print("{}\n", r.message);
    if (r.smoothed) printFigures(r);
    fmt::print("time: scaling {:.6f} s, refinement {:.6f} s, smoothing {:.6f} s, shortcuts {:.6f} s\n",
               r.scaling_time_s, r.refinement_time_s, r.smoothing_time_s, r.shortcut.time_s);
    return r.smoothed ? 0 : 1;
  }));
}

}  // namespace bboe
