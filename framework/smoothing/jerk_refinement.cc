#include "framework/smoothing/jerk_refinement.h"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>

#include "framework/smoothing/time_optimal_profile.h"

namespace bboe {

namespace {

// How much more an acceleration overshoot (relative to its limit) costs than the jerk.
constexpr double kPenaltyWeight = 1e3;
// The refinement keeps time-optimal's travel time bound up to float rounding.
constexpr double kTimeSlack = 1e-9;

double pathAcceleration(double x0, double x1, double dtau) { return (x1 - x0) / (2.0 * dtau); }

// The change of path acceleration between intervals j-1 and j (nodes j-1, j, j+1), scaled.
struct AccelerationChange {
  double dtau0, dtau1, scale;
  template <typename T>
  bool operator()(const T* x0, const T* x1, const T* x2, T* residual) const {
    residual[0] = T(scale) * ((x2[0] - x1[0]) / T(2.0 * dtau1) - (x1[0] - x0[0]) / T(2.0 * dtau0));
    return true;
  }
};

// One channel's acceleration at one end of an interval beyond its limit.
struct AccelerationExcess {
  AccelerationBound bound;
  template <typename T>
  bool operator()(const T* x0, const T* x1, T* residual) const {
    const T excess = abs(T(bound.alpha) * x0[0] + T(bound.beta) * x1[0]) - T(bound.limit);
    residual[0] = excess > T(0.0) ? T(kPenaltyWeight) * excess / T(bound.limit) : T(0.0);
    return true;
  }
};

}  // namespace

double profileJerk(const SpeedProblem& p, const std::vector<double>& x) {
  double total = 0.0;
  for (std::size_t j = 1; j + 1 < p.nodes(); ++j) {
    const double change = pathAcceleration(x[j], x[j + 1], p.tau[j + 1] - p.tau[j]) -
                          pathAcceleration(x[j - 1], x[j], p.tau[j] - p.tau[j - 1]);
    total += change * change;
  }
  return total;
}

RefinedProfile refineProfile(const SpeedProblem& p, const SpeedProfile& time_optimal, double margin,
                             const JerkRefinementOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::size_t nodes = p.nodes();
  RefinedProfile result{time_optimal, false, profileJerk(p, time_optimal.squared_speed), 0.0, 0.0};
  result.jerk_after = result.jerk_before;
  if (nodes < 3) return result;

  std::vector<double> x = time_optimal.squared_speed;
  const double slowdown = 1.0 / ((1.0 + options.max_time_increase) * (1.0 + options.max_time_increase));
  // Jerk residuals in units of the largest path acceleration, so the penalties weigh the same
  // on every path.
  double largest = 1e-12;
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    largest = std::max(largest, std::abs(pathAcceleration(x[j], x[j + 1], p.tau[j + 1] - p.tau[j])));
  }
  ceres::Problem problem;
  for (std::size_t j = 1; j + 1 < nodes; ++j) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AccelerationChange, 1, 1, 1, 1>(new AccelerationChange{
                                 p.tau[j] - p.tau[j - 1], p.tau[j + 1] - p.tau[j], 1.0 / largest}),
                             nullptr, &x[j - 1], &x[j], &x[j + 1]);
  }
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    forEachAccelerationBound(p, j, margin, [&](const AccelerationBound& b) {
      if (b.limit <= 0.0) return;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AccelerationExcess, 1, 1, 1>(new AccelerationExcess{b}),
                               nullptr, &x[j], &x[j + 1]);
    });
  }
  for (std::size_t j = 0; j < nodes; ++j) {
    const double optimum = time_optimal.squared_speed[j];
    if (optimum * slowdown >= optimum) {
      problem.SetParameterBlockConstant(&x[j]);
      continue;
    }
    problem.SetParameterLowerBound(&x[j], 0, optimum * slowdown);
    problem.SetParameterUpperBound(&x[j], 0, optimum);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.num_threads = 1;
  solver.max_num_iterations = options.max_iterations;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  // The penalties leave small overshoots; capping under the refined profile removes them.
  if (summary.IsSolutionUsable()) {
    SpeedProfile capped = timeOptimalProfile(p, margin, x);
    const double jerk = profileJerk(p, capped.squared_speed);
    const double bound = time_optimal.travel_time * (1.0 + options.max_time_increase) * (1.0 + kTimeSlack);
    if (capped.travel_time <= bound && jerk < result.jerk_before) {
      result.profile = std::move(capped);
      result.improved = true;
      result.jerk_after = jerk;
    }
  }
  result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace bboe
