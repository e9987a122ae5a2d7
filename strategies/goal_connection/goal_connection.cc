#include "strategies/goal_connection/goal_connection.h"

#include <ceres/ceres.h>

#include <algorithm>

#include "framework/world/state_validity_checker.h"

namespace bboe {

namespace {

// Residuals: the end state's weighted difference from the goal (angles as shortest rotations),
// the parts of the system's distance; and a light pull of each control toward its neighbour,
// so that the optimum does not chatter.
class EndStateError {
 public:
  EndStateError(const System& system, const State& from, const State& goal, int steps)
      : system_(system), from_(from), goal_(goal), steps_(steps) {}

  bool operator()(double const* const* controls, double* residuals) const {
    const int nu = system_.controlDim();
    State x = from_;
    Control u(nu);
    for (int k = 0; k < steps_; ++k) {
      for (int j = 0; j < nu; ++j) u[j] = controls[k][j];
      x = system_.step(x, u);
      if (!x.allFinite()) return false;
    }
    const State weighted = system_.difference(x, goal_).cwiseProduct(system_.distanceWeights());
    for (int i = 0; i < system_.stateDim(); ++i) residuals[i] = weighted[i];
    int r = system_.stateDim();
    for (int k = 1; k < steps_; ++k) {
      for (int j = 0; j < nu; ++j) residuals[r++] = kSmoothing * (controls[k][j] - controls[k - 1][j]);
    }
    return true;
  }

 private:
  static constexpr double kSmoothing = 1e-2;
  const System& system_;
  const State& from_;
  const State& goal_;
  int steps_;
};

}  // namespace

std::optional<std::vector<Control>> connectToGoal(const Scenario& scenario, const State& from,
                                                  const GoalConnectionOptions& options) {
  const System& system = *scenario.system;
  const int nu = system.controlDim();
  const int steps = options.steps;
  std::vector<std::vector<double>> blocks(static_cast<std::size_t>(steps), std::vector<double>(static_cast<std::size_t>(nu), 0.0));
  const ControlBounds& bounds = system.controlBounds();
  for (auto& block : blocks) {
    for (int j = 0; j < nu; ++j) block[static_cast<std::size_t>(j)] = std::clamp(0.0, bounds.lower[j], bounds.upper[j]);
  }

  auto* cost = new ceres::DynamicNumericDiffCostFunction<EndStateError>(
      new EndStateError(system, from, scenario.goal.goal, steps));
  for (int k = 0; k < steps; ++k) cost->AddParameterBlock(nu);
  cost->SetNumResiduals(system.stateDim() + (steps - 1) * nu);
  ceres::Problem problem;
  std::vector<double*> pointers;
  for (auto& block : blocks) pointers.push_back(block.data());
  problem.AddResidualBlock(cost, nullptr, pointers);
  for (double* p : pointers) {
    for (int j = 0; j < nu; ++j) {
      problem.SetParameterLowerBound(p, j, bounds.lower[j]);
      problem.SetParameterUpperBound(p, j, bounds.upper[j]);
    }
  }
  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.max_solver_time_in_seconds = std::max(options.max_seconds, 1e-3);
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  // The optimum is only a proposal: re-integrated and checked step by step here, and the whole
  // solution is validated again by its caller's user.
  const StateValidityChecker checker(system, scenario.world);
  ValidityWorkspace workspace;
  std::vector<Control> controls;
  State x = from;
  for (const auto& block : blocks) {
    const Control u = Eigen::Map<const Eigen::VectorXd>(block.data(), nu);
    x = system.step(x, u);
    controls.push_back(u);
    if (!checker.isValid(x, workspace)) return std::nullopt;
    if (scenario.goal.contains(x)) return controls;
  }
  return std::nullopt;
}

}  // namespace bboe
