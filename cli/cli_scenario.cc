// `bboe scenario show FILE [--svg OUT]` and `bboe scenario random --difficulty D --seed S -o FILE`.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <memory>
#include <vector>

#include "cli/cli_context.h"
#include "framework/drawing/scenario_drawing.h"
#include "framework/scenario/random_scenario.h"
#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

std::string stateText(const State& x) { return fmt::format("[{}]", fmt::join(x.begin(), x.end(), ", ")); }

void printWorld(const World& world) {
  if (world.spatial()) {
    const Box3& b = world.spatialBounds();
    fmt::print("bounds:    [{}, {}, {}] to [{}, {}, {}] ({} m x {} m x {} m)\n", b.min_x, b.min_y, b.min_z, b.max_x, b.max_y,
               b.max_z, b.max_x - b.min_x, b.max_y - b.min_y, b.max_z - b.min_z);
    fmt::print("obstacles: {} cuboids, grown by {} m\n", world.cuboids().size(), world.obstacleMargin());
    return;
  }
  const Aabb& b = world.bounds();
  const double world_area = (b.max_x - b.min_x) * (b.max_y - b.min_y);
  fmt::print("bounds:    [{}, {}] to [{}, {}] ({} m x {} m)\n", b.min_x, b.min_y, b.max_x, b.max_y, b.max_x - b.min_x,
             b.max_y - b.min_y);
  fmt::print("obstacles: {}\n", world.obstacles().size());
  fmt::print("coverage:  {:.1f} %\n", 100.0 * world.obstacleArea() / world_area);
}

void printSummary(const Scenario& s) {
  fmt::print("name:      {}\n", s.name);
  fmt::print("system:    {}\n", s.system->name());
  printWorld(s.world);
  fmt::print("start:     {}\n", stateText(s.start));
  fmt::print("goal:      {} ({})\n", stateText(s.goal.goal), s.goal.describe());
  fmt::print("distance:  {:.2f} m (start to goal, straight line)\n", s.system->positionDistance(s.start, s.goal.goal));
}

void addShowCommand(CLI::App& scenario, CliContext& ctx) {
  struct Options {
    std::string file;
    std::string svg;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = scenario.add_subcommand("show", "Print a scenario's summary; optionally draw it as SVG");
  cmd->add_option("file", options->file, "Scenario YAML file")->required();
  cmd->add_option("--svg", options->svg, "Write a drawing of the world and the robot at start and goal");
  cmd->callback(guarded(ctx, [&ctx, options] {
    const Scenario s = loadScenario(options->file, *ctx.systems);
    printSummary(s);
    if (!options->svg.empty()) {
      drawScenario(s).save(options->svg);
      fmt::print("drawing:   {}\n", options->svg);
    }
    return 0;
  }));
}

void addRandomCommand(CLI::App& scenario, CliContext& ctx) {
  struct Options {
    std::string difficulty;
    std::uint64_t seed = 0;
    std::string system = "diff_drive";
    std::string output;
  };
  auto options = std::make_shared<Options>();
  std::vector<std::string> names;
  for (const Difficulty& d : difficulties()) names.push_back(d.name);
  CLI::App* cmd = scenario.add_subcommand("random", "Generate a random, solvable scenario");
  cmd->add_option("--difficulty", options->difficulty, "Obstacle coverage level")->required()->check(CLI::IsMember(names));
  cmd->add_option("--seed", options->seed, "Random seed; the same seed gives the same scenario")
      ->required()
      ->check(wholeNumberAtLeast(0));
  cmd->add_option("--system", options->system, "Robot system")->capture_default_str();
  cmd->add_option("-o,--output", options->output, "Scenario YAML file to write")->required();
  cmd->callback(guarded(ctx, [&ctx, options] {
    const Scenario s = generateRandomScenario(options->difficulty, options->seed, *ctx.systems, options->system);
    writeFileAtomically(options->output, scenarioToYaml(s));
    fmt::print("wrote {}\n", options->output);
    return 0;
  }));
}

}  // namespace

void addScenarioCommands(CLI::App& app, CliContext& ctx) {
  CLI::App* scenario = app.add_subcommand("scenario", "Inspect and generate scenario files");
  scenario->require_subcommand(1);
  addShowCommand(*scenario, ctx);
  addRandomCommand(*scenario, ctx);
}

}  // namespace bboe
