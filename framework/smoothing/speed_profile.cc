#include "framework/smoothing/speed_profile.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace bboe {

namespace {

// Keeps 1 / speed finite; a node this slow is practically a stop.
constexpr double kMinSpeed = 1e-4;
// How much more an acceleration overshoot (relative to the limit) costs than travel time.
constexpr double kPenaltyWeight = 100.0;

// Half the squared residual is the time to cross the interval at speeds s0, s1 with constant
// dtau/dt acceleration: 2 dtau / (s0 + s1).
struct IntervalTime {
  double dtau;
  template <typename T>
  bool operator()(const T* s0, const T* s1, T* residual) const {
    residual[0] = sqrt(T(2.0 * dtau) / (s0[0] + s1[0]));
    return true;
  }
};

// The velocity change rate1 * s1 - rate0 * s0 over the interval's travel time, beyond the limit.
struct IntervalAcceleration {
  double dtau, rate0, rate1, limit;
  template <typename T>
  bool operator()(const T* s0, const T* s1, T* residual) const {
    const T acceleration = (T(rate1) * s1[0] - T(rate0) * s0[0]) * (s0[0] + s1[0]) / T(2.0 * dtau);
    const T excess = abs(acceleration) - T(limit);
    residual[0] = excess > T(0.0) ? T(kPenaltyWeight) * excess / T(limit) : T(0.0);
    return true;
  }
};

// The largest speed at a node whose velocity jump rate_out - rate_in fits into one step.
double jumpSpeedLimit(const SpeedProblem& p, std::size_t node, double margin) {
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < p.max_acceleration.size(); ++c) {
    const double jump = std::abs(p.rate_out[node][c] - p.rate_in[node][c]);
    if (jump > 0.0) limit = std::min(limit, margin * p.max_acceleration[c] * p.dt / jump);
  }
  return limit;
}

}  // namespace

SpeedProfile solveSpeedProfile(const SpeedProblem& p, double margin) {
  const std::size_t nodes = p.tau.size();
  SpeedProfile profile;
  std::vector<double> upper(nodes);
  profile.speed.resize(nodes);
  for (std::size_t j = 0; j < nodes; ++j) {
    upper[j] = std::max(kMinSpeed, std::min(p.max_speed[j], jumpSpeedLimit(p, j, margin)));
    // A slow, nearly feasible start: the optimiser only has to speed up.
    profile.speed[j] = std::min(upper[j], 0.1);
  }

  ceres::Problem problem;
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    double* s0 = &profile.speed[j];
    double* s1 = &profile.speed[j + 1];
    const double dtau = p.tau[j + 1] - p.tau[j];
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<IntervalTime, 1, 1, 1>(new IntervalTime{dtau}), nullptr,
                             s0, s1);
    for (std::size_t c = 0; c < p.max_acceleration.size(); ++c) {
      const IntervalAcceleration cost{dtau, p.rate_out[j][c], p.rate_in[j + 1][c], margin * p.max_acceleration[c]};
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<IntervalAcceleration, 1, 1, 1>(
                                   new IntervalAcceleration(cost)),
                               nullptr, s0, s1);
    }
  }
  for (std::size_t j = 0; j < nodes; ++j) {
    problem.SetParameterLowerBound(&profile.speed[j], 0, kMinSpeed);
    problem.SetParameterUpperBound(&profile.speed[j], 0, upper[j]);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.num_threads = 1;
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  const auto started = std::chrono::steady_clock::now();
  ceres::Solve(options, &problem, &summary);
  profile.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  profile.converged = summary.IsSolutionUsable();
  profile.message = summary.BriefReport();
  return profile;
}

}  // namespace bboe
