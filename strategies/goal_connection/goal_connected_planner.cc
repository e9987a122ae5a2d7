#include "strategies/goal_connection/goal_connected_planner.h"

#include <algorithm>
#include <variant>

#include "framework/solution/solution_steps.h"
#include "strategies/extender.h"
#include "strategies/goal_connection/goal_connection.h"

namespace bboe {

namespace {

class GoalConnectedPlanner final : public Planner {
 public:
  GoalConnectedPlanner(std::string name, std::unique_ptr<Planner> inner) : name_(std::move(name)), inner_(std::move(inner)) {
    // The inner planner's parameters, under their own names (its fields, which it owns).
    for (const ParamSpec& spec : inner_->params().specs()) {
      std::visit([&](auto* field) { declareLike(spec, field); }, spec.field);
    }
    params_.declare("relaxed_radius", &relaxed_radius_, 1e-6, 1e3,
                    "the inner planner aims for the goal's whole-state ball grown to this radius");
    params_.declare("connect_steps", &options_.steps, 1, 1000, "dt steps of the goal-connection trajectory");
    params_.declare("connect_from", &connect_from_, 1, 100,
                    "connection attempts per inner solution: from its end, then 10 steps earlier each time");
  }

  std::string name() const override { return name_; }
  void setup(const PlanningProblem& problem) override { inner_->setup(problem); }
  // The inner planner's parameters are set through this one's, so the check reads these.
  void checkParams(const System& system) const override { refuseThetaWithoutNonPose(system, params_); }

  PlanResult solve(const PlanningProblem& problem, const Termination& termination) override {
    const Scenario& scenario = *problem.scenario;
    if (!scenario.goal.ball) return inner_->solve(problem, termination);
    // The same world and goal state, the ball grown (a World is not copyable: rebuilt once).
    GoalRegion goal = scenario.goal;
    GoalBall grown = *goal.ball;
    grown.radius = std::max(grown.radius, relaxed_radius_);
    goal.ball = std::make_shared<const GoalBall>(grown);
    const Scenario relaxed{scenario.name, scenario.path, scenario.system,
                           scenario.world.rebuilt(), scenario.start, std::move(goal)};
    PlanningProblem inner_problem = problem;
    inner_problem.scenario = &relaxed;
    const System& system = *scenario.system;

    PlanResult result;
    PlannerStatistics total;
    for (std::uint64_t round = 0; total.iterations < termination.maxIterations() && termination.remainingSeconds() > 0.0; ++round) {
      inner_problem.seed = problem.seed + round * 0x9E3779B97F4A7C15ULL;
      // Each round gets what is left of the budget, iterations included.
      const Termination rest(termination.remainingSeconds(), termination.maxIterations() - total.iterations);
      result = inner_->solve(inner_problem, rest);
      accumulate(total, result.statistics);
      if (!result.solution.solved) break;
      if (connect(scenario, system, termination, result)) {
        total.time_to_first_solution_s = termination.elapsedSeconds();
        total.first_solution_cost = result.solution.cost;
        finish(result, total, termination);
        return result;
      }
    }
    result.solution.solved = false;
    result.solution.segments.clear();
    result.solution.cost = 0.0;
    total.time_to_first_solution_s = -1.0;
    total.first_solution_cost = -1.0;
    finish(result, total, termination);
    return result;
  }

 private:
  template <typename Field>
  void declareLike(const ParamSpec& spec, Field* field) {
    if constexpr (std::is_same_v<Field, bool>) {
      params_.declare(spec.name, field, spec.doc);
    } else if constexpr (std::is_same_v<Field, std::string>) {
      params_.declare(spec.name, field, spec.choices, spec.doc);
    } else if constexpr (std::is_same_v<Field, int>) {
      params_.declare(spec.name, field, static_cast<int>(spec.min), static_cast<int>(spec.max), spec.doc);
    } else {
      params_.declare(spec.name, field, spec.min, spec.max, spec.doc);
    }
  }

  // The counters of every round, so a result reports all the work its budget paid for.
  static void accumulate(PlannerStatistics& total, const PlannerStatistics& round) {
    total.iterations += round.iterations;
    total.propagation_attempts += round.propagation_attempts;
    total.collision_checks += round.collision_checks;
    total.forward_tree_size = round.forward_tree_size;
    total.reverse_tree_size = round.reverse_tree_size;
  }

  void finish(PlanResult& result, PlannerStatistics total, const Termination& termination) const {
    total.phases = result.statistics.phases;
    result.statistics = std::move(total);
    result.solution.time_s = termination.elapsedSeconds();
    result.solution.statistics = result.statistics.toJson();
  }

  // Replaces the tail of the inner solution by a connection to the exact goal, when one exists
  // (an inner solution already inside the exact goal is kept as it is).
  bool connect(const Scenario& scenario, const System& system, const Termination& termination, PlanResult& result) const {
    const std::vector<Control> path = stepControls(result.solution, system);
    const std::vector<State> states = stepStates(result.solution.start, path, system);
    if (scenario.goal.contains(states.back())) return true;
    for (int attempt = 0; attempt < connect_from_ && termination.remainingSeconds() > 0.0; ++attempt) {
      const int from = static_cast<int>(path.size()) - 10 * attempt;
      if (from < 0) break;
      GoalConnectionOptions options = options_;
      options.max_seconds = termination.remainingSeconds();
      const std::optional<std::vector<Control>> tail = connectToGoal(scenario, states[static_cast<std::size_t>(from)], options);
      if (!tail) continue;
      std::vector<Control> controls(path.begin(), path.begin() + from);
      controls.insert(controls.end(), tail->begin(), tail->end());
      Solution connected = solutionFromControls(result.solution.start, controls, system, result.solution.scenario);
      connected.planner_name = name_;
      connected.planner_params = result.solution.planner_params;  // keeps the inner's bundle label
      const nlohmann::json own = params_.values();
      for (const auto& [key, value] : own.items()) connected.planner_params[key] = value;
      connected.seed = result.solution.seed;
      connected.setup_time_s = result.solution.setup_time_s;
      result.solution = std::move(connected);
      return true;
    }
    return false;
  }

  std::string name_;
  std::unique_ptr<Planner> inner_;
  GoalConnectionOptions options_;
  double relaxed_radius_ = 0.3;
  int connect_from_ = 3;
};

}  // namespace

std::unique_ptr<Planner> makeGoalConnected(std::string name, std::unique_ptr<Planner> inner) {
  return std::make_unique<GoalConnectedPlanner>(std::move(name), std::move(inner));
}

}  // namespace bboe
