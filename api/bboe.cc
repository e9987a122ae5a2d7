#include "bboe/bboe.h"

namespace bboe {

Scenario loadScenario(const std::string& path) { return loadScenario(path, systemRegistry()); }

std::vector<std::string> plannerNames() { return plannerRegistry().names(); }

std::unique_ptr<Planner> makePlanner(const std::string& name, const std::map<std::string, std::string>& params) {
  std::unique_ptr<Planner> planner = plannerRegistry().make(name);
  for (const auto& [key, value] : params) planner->params().set(key, value);
  return planner;
}

PlanOutcome plan(const Scenario& scenario, const PlanRequest& request) {
  std::unique_ptr<Planner> planner = makePlanner(request.planner, request.params);
  PlanningProblem problem;
  problem.scenario = &scenario;
  problem.bundle = request.bundle;
  problem.bundle_label = request.bundle_label;
  problem.seed = request.seed;
  problem.sketch_trees = request.sketch_trees;
  PlanOutcome outcome{setupAndSolve(*planner, problem, request.time_limit_s, request.max_iterations), {}};
  Solution& solution = outcome.result.solution;
  if (solution.solved) {
    outcome.validation = validateSolution(scenario, solution);
    solution.statistics["validated"] = outcome.validation.valid;
  } else {
    outcome.validation.verdict = "not solved within the budget";
  }
  return outcome;
}

}  // namespace bboe
