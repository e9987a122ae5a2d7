#include "experiments/child_process_trial.h"

#include <fmt/core.h>
#include <unistd.h>

#include <filesystem>
#include <limits>

#include "experiments/process_runner.h"
#include "framework/core/input_error.h"
#include "framework/solution/solution.h"
#include "strategies/plugins.h"

namespace bboe {

bool plannerNeedsOwnProcess(const std::string& planner) { return planner.starts_with("ompl."); }

PlanResult planInChildProcess(const Scenario& scenario, const PlannerConfig& config, const TrialSpec& spec,
                              const Manifest& manifest) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("bboe-trial-{}-{:016x}", ::getpid(), spec.seed);
  fs::create_directories(dir);
  const fs::path scenario_file = dir / "scenario.yaml";
  const fs::path solution_file = dir / "solution.json";
  writeFileAtomically(scenario_file.string(), scenarioToYaml(scenario));

  std::vector<std::string> argv = {currentExecutable()};
  for (const std::string& plugin : loadedPlugins()) argv.insert(argv.end(), {"--plugin", plugin});
  argv.insert(argv.end(), {"plan", scenario_file.string(), "--planner", config.planner, "--seed", std::to_string(spec.seed),
                           "--time-limit", fmt::format("{}", manifest.time_limit_s), "--out", solution_file.string()});
  if (manifest.max_iterations != std::numeric_limits<std::uint64_t>::max()) {
    argv.insert(argv.end(), {"--max-iterations", std::to_string(manifest.max_iterations)});
  }
  for (const auto& [key, value] : config.params.items()) {
    argv.insert(argv.end(), {"--param", key + "=" + (value.is_string() ? value.get<std::string>() : value.dump())});
  }
  const int code = runProcess(argv);
  if (code == 2 || !fs::is_regular_file(solution_file)) {
    fs::remove_all(dir);
    throw InputError(manifest.source, config.label, fmt::format("`bboe plan` in a child process failed (exit {})", code));
  }
  PlanResult result;
  result.solution = loadSolution(solution_file.string());
  result.statistics = PlannerStatistics::fromJson(result.solution.statistics);
  fs::remove_all(dir);
  return result;
}

}  // namespace bboe
