// `bboe smooth SCENARIO SOLUTION --out SMOOTHED.json`: time-scales a valid solution so a robot
// with the model's acceleration limits can follow it; exit 1 (input written unchanged) when it cannot.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <memory>
#include <string>

#include "cli/cli_context.h"
#include "framework/scenario/scenario.h"
#include "framework/smoothing/smoother.h"
#include "framework/solution/solution.h"

namespace bboe {

namespace {

struct SmoothArguments {
  std::string scenario;
  std::string solution;
  std::string out;
};

void printFigures(const SmoothingReport& r) {
  fmt::print("travel time: {:.2f} s -> {:.2f} s\n", r.travel_time_before, r.travel_time_after);
  fmt::print("path length: {:.3f} m -> {:.3f} m\n", r.path_length_before, r.path_length_after);
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    fmt::print("peak acceleration of {}: {:.3f} -> {:.3f} (limit {:g})\n", r.channels[c],
               r.peak_acceleration_before[c], r.peak_acceleration_after[c], r.acceleration_limit[c]);
  }
}

}  // namespace

void addSmoothCommand(CLI::App& app, CliContext& ctx) {
  CLI::App* cmd = app.add_subcommand("smooth", "Time-scale a solution to the model's velocity and acceleration limits");
  auto args = std::make_shared<SmoothArguments>();  // owned by the callback, which outlives this function
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("solution", args->solution, "Solution JSON file (bboe-solution/1) that passes bboe validate")
      ->required();
  cmd->add_option("--out", args->out, "Where to write the smoothed solution")->required();
  cmd->callback(guarded(ctx, [&ctx, args] {
    const Scenario scenario = loadScenario(args->scenario, *ctx.systems);
    const SmoothingResult result = smoothSolution(scenario, loadSolution(args->solution));
    saveSolution(result.solution, args->out);
    fmt::print("{}\n", result.report.message);
    if (result.report.smoothed) printFigures(result.report);
    fmt::print("ceres solve time: {:.3f} s\n", result.report.solve_time_s);
    return result.report.smoothed ? 0 : 1;
  }));
}

}  // namespace bboe
