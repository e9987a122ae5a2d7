#include "framework/optimization/trajectory_optimizer.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/core/input_error.h"
#include "framework/solution/solution_steps.h"

namespace bboe {

namespace {

// One step's defect: the system's own step from x_k under u_k, for s dt, against x_{k+1}. The
// first step's start and the last step's end are constants (the start and the exact goal); the
// time scale s is a variable of the free-time solve only.
class StepDefect {
 public:
  StepDefect(const System& system, const State* fixed_from, const State* fixed_to, bool free_scale, double weight)
      : system_(system), fixed_from_(fixed_from), fixed_to_(fixed_to), free_scale_(free_scale), weight_(weight) {}

  bool operator()(double const* const* blocks, double* residuals) const {
    const int n = system_.stateDim();
    const int m = system_.controlDim();
    int i = 0;
    const double* from = fixed_from_ != nullptr ? fixed_from_->data() : blocks[i++];
    const double* u = blocks[i++];
    const double h = system_.dt() * (free_scale_ ? blocks[i++][0] : 1.0);
    const double* to = fixed_to_ != nullptr ? fixed_to_->data() : blocks[i++];
    const State next = system_.stepBy(Eigen::Map<const State>(from, n), Eigen::Map<const Control>(u, m), h);
    if (!next.allFinite()) return false;
    const State defect = system_.difference(Eigen::Map<const State>(to, n), next);
    for (int j = 0; j < n; ++j) residuals[j] = weight_ * defect[j];
    return true;
  }

 private:
  const System& system_;
  const State* fixed_from_;
  const State* fixed_to_;
  bool free_scale_;
  double weight_;
};

// weight (u_k - u_{k-1}): keeps the optimum from chattering between the bounds.
class ControlPull final : public ceres::CostFunction {
 public:
  ControlPull(int control_dim, double weight) : m_(control_dim), weight_(weight) {
    set_num_residuals(m_);
    mutable_parameter_block_sizes()->push_back(m_);
    mutable_parameter_block_sizes()->push_back(m_);
  }

  bool Evaluate(double const* const* blocks, double* residuals, double** jacobians) const override {
    for (int j = 0; j < m_; ++j) residuals[j] = weight_ * (blocks[1][j] - blocks[0][j]);
    if (jacobians == nullptr) return true;
    for (int b = 0; b < 2; ++b) {
      if (jacobians[b] == nullptr) continue;
      std::fill(jacobians[b], jacobians[b] + m_ * m_, 0.0);
      for (int j = 0; j < m_; ++j) jacobians[b][j * m_ + j] = b == 0 ? -weight_ : weight_;
    }
    return true;
  }

 private:
  int m_;
  double weight_;
};

// Half its square is weight * K dt s, the travel time: r = sqrt(2 weight K dt s).
class TravelTime final : public ceres::SizedCostFunction<1, 1> {
 public:
  TravelTime(double seconds_at_full_scale, double weight) : a_(2.0 * weight * seconds_at_full_scale) {}

  bool Evaluate(double const* const* blocks, double* residuals, double** jacobians) const override {
    residuals[0] = std::sqrt(a_ * std::max(blocks[0][0], 1e-12));
    if (jacobians != nullptr && jacobians[0] != nullptr) jacobians[0][0] = 0.5 * a_ / residuals[0];
    return true;
  }

 private:
  double a_;
};

// The shooting variables: states[0] is the start and states.back() the goal (both constants),
// controls[k] leads from states[k] to states[k + 1] in scale * dt.
struct Shooting {
  std::vector<State> states;
  std::vector<Control> controls;
  double scale = 1.0;
};

bool solve(const System& system, Shooting& shooting, bool free_scale, const TrajectoryOptimizerOptions& options) {
  const int steps = static_cast<int>(shooting.controls.size());
  const int n = system.stateDim();
  const int m = system.controlDim();
  const State& start = shooting.states.front();
  const State& goal = shooting.states.back();
  ceres::Problem problem;
  for (int k = 0; k < steps; ++k) {
    auto* defect = new ceres::DynamicNumericDiffCostFunction<StepDefect>(new StepDefect(
        system, k == 0 ? &start : nullptr, k == steps - 1 ? &goal : nullptr, free_scale, options.dynamics_weight));
    std::vector<double*> blocks;
    if (k > 0) {
      defect->AddParameterBlock(n);
      blocks.push_back(shooting.states[static_cast<std::size_t>(k)].data());
    }
    defect->AddParameterBlock(m);
    blocks.push_back(shooting.controls[static_cast<std::size_t>(k)].data());
    if (free_scale) {
      defect->AddParameterBlock(1);
      blocks.push_back(&shooting.scale);
    }
    if (k < steps - 1) {
      defect->AddParameterBlock(n);
      blocks.push_back(shooting.states[static_cast<std::size_t>(k) + 1].data());
    }
    defect->SetNumResiduals(n);
    problem.AddResidualBlock(defect, nullptr, blocks);
  }
  for (int k = 1; k < steps; ++k) {
    problem.AddResidualBlock(new ControlPull(m, options.smoothness_weight), nullptr,
                             shooting.controls[static_cast<std::size_t>(k) - 1].data(),
                             shooting.controls[static_cast<std::size_t>(k)].data());
  }
  const ControlBounds& controls = system.controlBounds();
  for (Control& u : shooting.controls) {
    for (int j = 0; j < m; ++j) {
      problem.SetParameterLowerBound(u.data(), j, controls.lower[j]);
      problem.SetParameterUpperBound(u.data(), j, controls.upper[j]);
    }
  }
  // Bounded components stay within their bounds; positions (the world bounds them) and angles
  // (which wrap) are free.
  const StateBounds& states = system.stateBounds();
  const std::vector<int>& angles = system.angleIndices();
  for (int k = 1; k < steps; ++k) {
    double* x = shooting.states[static_cast<std::size_t>(k)].data();
    for (int i = 0; i < n; ++i) {
      if (std::find(angles.begin(), angles.end(), i) != angles.end()) continue;
      if (std::isfinite(states.lower[i])) problem.SetParameterLowerBound(x, i, states.lower[i]);
      if (std::isfinite(states.upper[i])) problem.SetParameterUpperBound(x, i, states.upper[i]);
    }
  }
  if (free_scale) {
    problem.AddResidualBlock(new TravelTime(steps * system.dt(), options.time_weight), nullptr, &shooting.scale);
    problem.SetParameterLowerBound(&shooting.scale, 0, options.min_time_scale);
    problem.SetParameterUpperBound(&shooting.scale, 0, 1.0);
  }
  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-12;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  return summary.IsSolutionUsable();
}

// The free-time solution as `steps` whole steps of dt: each new step takes the control of the
// old step at its middle, each new state the old state nearest in path fraction.
Shooting rediscretised(const Shooting& free_time, int steps) {
  const int old_steps = static_cast<int>(free_time.controls.size());
  Shooting fixed;
  for (int j = 0; j < steps; ++j) {
    const int k = std::min(old_steps - 1, static_cast<int>((j + 0.5) * old_steps / steps));
    fixed.controls.push_back(free_time.controls[static_cast<std::size_t>(k)]);
  }
  for (int j = 0; j <= steps; ++j) {
    const long k = std::lround(static_cast<double>(j) * old_steps / steps);
    fixed.states.push_back(free_time.states[static_cast<std::size_t>(std::min<long>(k, old_steps))]);
  }
  return fixed;
}

// Every control within its bounds and every state it leads to finite.
bool feasible(const System& system, const std::vector<Control>& controls, const std::vector<State>& states) {
  return std::all_of(controls.begin(), controls.end(), [&](const Control& u) { return system.controlInBounds(u); }) &&
         std::all_of(states.begin(), states.end(), [](const State& x) { return x.allFinite(); });
}

}  // namespace

void TrajectoryOptimizerOptions::check(const std::string& source) const {
  if (!(min_time_scale > 0.0 && min_time_scale <= 1.0)) {
    throw InputError(source, "min_time_scale", fmt::format("expected a number in (0, 1], got {}", min_time_scale));
  }
  for (const auto& [field, value] : {std::pair{"dynamics_weight", dynamics_weight}, std::pair{"time_weight", time_weight},
                                     std::pair{"goal_tolerance", goal_tolerance}}) {
    if (!(value > 0.0 && std::isfinite(value))) {
      throw InputError(source, field, fmt::format("expected a positive number, got {}", value));
    }
  }
  if (!(smoothness_weight >= 0.0 && std::isfinite(smoothness_weight))) {
    throw InputError(source, "smoothness_weight", fmt::format("expected a non-negative number, got {}", smoothness_weight));
  }
  if (max_iterations < 1) throw InputError(source, "max_iterations", "expected a positive count");
  if (max_extra_steps < 0) throw InputError(source, "max_extra_steps", "expected a non-negative count");
}

OptimizedTrajectory optimizeTrajectory(const System& system, const State& start, const State& goal,
                                       const std::vector<Control>& controls, const TrajectoryOptimizerOptions& options) {
  OptimizedTrajectory result;
  result.controls = controls;
  Shooting free_time;
  free_time.controls = controls;
  free_time.states = stepStates(start, controls, system);
  result.goal_error = system.distance(free_time.states.back(), goal);
  const int steps = static_cast<int>(controls.size());
  if (steps < 2) {
    result.why = "fewer than two steps: nothing to shorten";
    return result;
  }
  free_time.states.back() = goal;
  ++result.solves;
  if (!solve(system, free_time, true, options)) {
    result.why = "the free-time solve found no usable solution";
    return result;
  }
  const int shortest = std::max(1, static_cast<int>(std::ceil(steps * free_time.scale - 1e-9)));
  const int longest = std::min(steps - 1, shortest + options.max_extra_steps);
  for (int fewer = shortest; fewer <= longest; ++fewer) {
    Shooting fixed = rediscretised(free_time, fewer);
    ++result.solves;
    if (!solve(system, fixed, false, options)) continue;
    const std::vector<State> states = stepStates(start, fixed.controls, system);
    const double error = system.distance(states.back(), goal);
    if (feasible(system, fixed.controls, states) && error <= options.goal_tolerance) {
      result.controls = std::move(fixed.controls);
      result.improved = true;
      result.goal_error = error;
      return result;
    }
  }
  result.why = shortest >= steps
                   ? fmt::format("the free-time solve kept all {} steps (time scale {:.3f})", steps, free_time.scale)
                   : fmt::format("no re-discretisation to {}-{} of the {} steps reaches the goal within {}", shortest,
                                 longest, steps, options.goal_tolerance);
  return result;
}

}  // namespace bboe
