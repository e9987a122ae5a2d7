// `bboe validate SCENARIO SOLUTION`: the independent check of a solution file.
#include <fmt/core.h>

#include <memory>

#include "cli/cli_context.h"
#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"
#include "framework/validation/validator.h"

namespace bboe {

void addValidateCommand(CLI::App& app, CliContext& ctx) {
  CLI::App* cmd = app.add_subcommand("validate", "Re-integrate and re-check a solution file against its scenario");
  // Owned by the callback, which outlives this function.
  auto paths = std::make_shared<std::pair<std::string, std::string>>();
  cmd->add_option("scenario", paths->first, "Scenario YAML file")->required();
  cmd->add_option("solution", paths->second, "Solution JSON file (bboe-solution/1)")->required();
  cmd->callback(guarded(ctx, [&ctx, paths] {
    const Scenario scenario = loadScenario(paths->first, *ctx.systems);
    const Solution solution = loadSolution(paths->second);
    const ValidationReport report = validateSolution(scenario, solution);
    fmt::print("{}\n", report.verdict);
    return report.valid ? 0 : 1;
  }));
}

}  // namespace bboe
