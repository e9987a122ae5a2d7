#include "framework/steering/optimized_steer.h"

#include <ceres/ceres.h>

#include <algorithm>

namespace bboe {

namespace {

// Residuals: the end state's weighted difference from the target (angles as shortest
// rotations), the parts of the system's distance; and the pull between neighbouring controls.
class EndStateError {
 public:
  EndStateError(const System& system, const State& from, const State& target, int steps)
      : system_(system), from_(from), target_(target), steps_(steps) {}

  bool operator()(double const* const* controls, double* residuals) const {
    const int nu = system_.controlDim();
    State x = from_;
    Control u(nu);
    for (int k = 0; k < steps_; ++k) {
      for (int j = 0; j < nu; ++j) u[j] = controls[k][j];
      x = system_.step(x, u);
      if (!x.allFinite()) return false;
    }
    const State weighted = system_.difference(x, target_).cwiseProduct(system_.distanceWeights());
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
  const State& target_;
  int steps_;
};

}  // namespace

OptimizedSteer optimizeSteer(const System& system, const State& from, const State& target,
                             const OptimizedSteerOptions& options) {
  const int nu = system.controlDim();
  const int steps = std::max(1, options.steps);
  const ControlBounds& bounds = system.controlBounds();
  std::vector<std::vector<double>> blocks(static_cast<std::size_t>(steps), std::vector<double>(static_cast<std::size_t>(nu)));
  for (auto& block : blocks) {
    for (int j = 0; j < nu; ++j) block[static_cast<std::size_t>(j)] = std::clamp(0.0, bounds.lower[j], bounds.upper[j]);
  }
  auto* cost = new ceres::DynamicNumericDiffCostFunction<EndStateError>(new EndStateError(system, from, target, steps));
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

  OptimizedSteer result;
  result.end = from;
  for (const auto& block : blocks) {
    result.controls.push_back(Eigen::Map<const Eigen::VectorXd>(block.data(), nu));
    result.end = system.step(result.end, result.controls.back());
  }
  result.error = system.difference(result.end, target).cwiseProduct(system.distanceWeights()).norm();
  return result;
}

}  // namespace bboe
