#include "framework/planning/planner.h"

#include <chrono>

namespace bboe {

PlanResult setupAndSolve(Planner& planner, const PlanningProblem& problem, double time_limit_s, std::uint64_t max_iterations) {
  if (problem.scenario) planner.checkParams(*problem.scenario->system);
  const auto start = std::chrono::steady_clock::now();
  planner.setup(problem);
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PlanResult result = planner.solve(problem, Termination(time_limit_s, max_iterations));
  result.solution.setup_time_s = setup_s;
  return result;
}

}  // namespace bboe
