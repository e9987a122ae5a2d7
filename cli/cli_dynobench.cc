// `bboe import dynobench PROBLEM TRAJECTORY -o OUT.json` and
// `bboe export SOLUTION --dynobench OUT.yaml`: solutions to and from dynobench's files.
#include <fmt/core.h>

#include <memory>

#include "cli/cli_context.h"
#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "framework/solution/dynobench_trajectory.h"
#include "framework/solution/solution.h"
#include "framework/validation/validator.h"
#include "systems/system_registry.h"

namespace bboe {

namespace {

struct ImportPaths {
  std::string scenario;
  std::string input;
  std::string output;
};

}  // namespace

int exportDynobench(const std::string& solution_path, const std::string& out_path, CliContext& ctx) {
  const Solution solution = loadSolution(solution_path);
  if (!ctx.systems->find(solution.system)) {
    throw InputError(solution_path, "system", fmt::format("unknown system '{}'", solution.system));
  }
  // The solution's own system (dynobench's types integrate as dynobench does), so the states
  // written are the ones its controls give.
  const std::shared_ptr<const System> system = ctx.systems->makeDefault(solution.system);
  writeFileAtomically(out_path, dynobenchTrajectoryYaml(solution, *system));
  fmt::print("{}\n", out_path);
  return 0;
}

void addDynobenchCommands(CLI::App& app, CliContext& ctx) {
  CLI::App* import = app.add_subcommand("import", "Turn another tool's solution into bboe-solution/1");
  import->require_subcommand(1);
  CLI::App* dynobench = import->add_subcommand(
      "dynobench", "A dynobench trajectory (states and actions at dt): its actions re-integrated with our System, then validated");
  auto in = std::make_shared<ImportPaths>();
  dynobench->add_option("problem", in->scenario, "The dynobench problem (scenario YAML)")->required();
  dynobench->add_option("trajectory", in->input, "dynobench trajectory YAML (e.g. iDb-A*'s solution)")->required();
  dynobench->add_option("-o,--out", in->output, "Solution JSON to write")->required();
  dynobench->callback(guarded(ctx, [&ctx, in] {
    const Scenario scenario = loadScenario(in->scenario, *ctx.systems);
    const Solution solution =
        solutionFromDynobench(loadDynobenchTrajectory(in->input, *scenario.system), *scenario.system, scenario.name);
    saveSolution(solution, in->output);
    const ValidationReport report = validateSolution(scenario, solution);
    fmt::print("{}: {}\n", in->output, report.verdict);
    return report.valid ? 0 : 1;
  }));
}

}  // namespace bboe
