#include "experiments/trial_runner.h"

#include <chrono>
#include <limits>
#include <exception>

#include "experiments/child_process_trial.h"
#include "framework/validation/validator.h"

namespace bboe {

TrialOutcome runTrial(const Scenario& scenario, const PlannerConfig& config, const TrialSpec& spec, const Manifest& manifest) {
  TrialOutcome outcome;
  outcome.spec = spec;
  const auto start = std::chrono::steady_clock::now();
  try {
    PlanResult result;
    if (plannerNeedsOwnProcess(config.planner)) {
      result = planInChildProcess(scenario, config, spec, manifest);
    } else {
      std::unique_ptr<Planner> planner = makePlanner(config, manifest.source);
      PlanningProblem problem;
      problem.scenario = &scenario;
      problem.seed = spec.seed;
      result = setupAndSolve(*planner, problem, manifest.time_limit_s, manifest.max_iterations);
    }
    outcome.statistics = std::move(result.statistics);
    outcome.solution = std::move(result.solution);
    if (!outcome.solution.solved) {
      outcome.status = RunStatus::kTimeout;
      outcome.verdict = "not solved within the budget";
    } else {
      const ValidationReport report = validateSolution(scenario, outcome.solution);
      outcome.solution.statistics["validated"] = report.valid;
      outcome.solved = report.valid;
      outcome.status = report.valid ? RunStatus::kExactSolution : RunStatus::kInvalidSolution;
      outcome.verdict = report.verdict;
    }
  } catch (const std::exception& e) {
    // One failing trial must not take a long sweep down; it is recorded as a crash.
    outcome.status = RunStatus::kCrash;
    outcome.verdict = std::string("planner threw: ") + e.what();
  }
  outcome.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Outside the planning clock: smoothing is post-processing, timed by its own report.
  if (outcome.solved && manifest.smooth) {
    SmoothingOptions options = *manifest.smooth;
    // An iteration-bound sweep must give the same results on any machine, so its shortcuts stop
    // on their attempt counts only, never on the clock.
    if (manifest.max_iterations) options.shortcuts.time_budget_s = std::numeric_limits<double>::infinity();
    options.shortcuts.seed = spec.seed;
    try {
      outcome.smoothing = smoothSolution(scenario, outcome.solution, options).report;
    } catch (const std::exception& e) {
      outcome.smoothing = SmoothingReport{};
      outcome.smoothing->message = std::string("input unchanged: ") + e.what();
    }
  }
  return outcome;
}

}  // namespace bboe
