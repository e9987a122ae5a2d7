#include "framework/smoothing/jerk_refinement.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "framework/smoothing/time_optimal_profile.h"

namespace bboe {

namespace {

// Knots every kKnotSpacing nodes (and the last): between knots x is linear in tau, so the path
// acceleration is constant there and the jerk sits at the knots. Measured on hard seeds 1-3:
// spacing 1 cut the jerk by 3-8 % in 11 ms, 2 by 13-33 % in 4-7 ms, 4 by 16-36 % in 2-5 ms, and
// at 8 the capped profile overran the travel-time bound.
constexpr std::size_t kKnotSpacing = 4;
// The refinement keeps time-optimal's travel time bound up to float rounding.
constexpr double kTimeSlack = 1e-9;

double pathAcceleration(double x0, double x1, double dtau) { return (x1 - x0) / (2.0 * dtau); }

// Each knot's squared speed lives in its box [low, high] through x = low + (high - low)(1 + tanh z)/2,
// so Ceres solves an unconstrained problem (bound-constrained steps need many more
// evaluations), started at z = 0, the middle of the box.
struct Box {
  double low, high;
  double value(double z) const { return low + (high - low) * 0.5 * (1.0 + std::tanh(z)); }
  double slope(double z) const {
    const double t = std::tanh(z);
    return (high - low) * 0.5 * (1.0 - t * t);
  }
};

// The change of path acceleration at knot k+1, between knot intervals (k, k+1) and (k+1, k+2).
class AccelerationChange final : public ceres::SizedCostFunction<1, 1, 1, 1> {
 public:
  AccelerationChange(const Box* boxes, double dtau0, double dtau1, double scale)
      : boxes_(boxes), w0_(scale / (2.0 * dtau0)), w1_(scale / (2.0 * dtau1)) {}

  bool Evaluate(double const* const* z, double* residual, double** jacobians) const override {
    double x[3];
    for (int i = 0; i < 3; ++i) x[i] = boxes_[i].value(z[i][0]);
    residual[0] = w1_ * (x[2] - x[1]) - w0_ * (x[1] - x[0]);
    if (jacobians != nullptr) {
      const double d[3] = {w0_, -w0_ - w1_, w1_};
      for (int i = 0; i < 3; ++i) {
        if (jacobians[i] != nullptr) jacobians[i][0] = d[i] * boxes_[i].slope(z[i][0]);
      }
    }
    return true;
  }

 private:
  const Box* boxes_;  // the three knots' boxes
  double w0_, w1_;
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

RefinedProfile refineProfile(const SpeedProblem& p, const SpeedProfile& time_optimal,
                             const JerkRefinementOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::size_t nodes = p.nodes();
  const std::vector<double>& optimum = time_optimal.squared_speed;
  RefinedProfile result{time_optimal, false, profileJerk(p, optimum), 0.0, 0.0};
  result.jerk_after = result.jerk_before;
  std::vector<std::size_t> knots;
  for (std::size_t j = 0; j < nodes; j += kKnotSpacing) knots.push_back(j);
  if (knots.empty() || knots.back() != nodes - 1) knots.push_back(nodes - 1);
  const std::size_t count = knots.size();
  if (count < 3 || options.max_iterations == 0) return result;

  const double slowdown = 1.0 / ((1.0 + options.max_time_increase) * (1.0 + options.max_time_increase));
  std::vector<Box> boxes(count);
  for (std::size_t k = 0; k < count; ++k) boxes[k] = {optimum[knots[k]] * slowdown, optimum[knots[k]]};
  // Residuals in units of the largest path acceleration, the same on every path.
  double largest = 1e-12;
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    largest = std::max(largest, std::abs(pathAcceleration(optimum[j], optimum[j + 1], p.tau[j + 1] - p.tau[j])));
  }
  std::vector<double> z(count, 0.0);
  ceres::Problem::Options problem_options;
  problem_options.disable_all_safety_checks = true;  // every block is built right here
  ceres::Problem problem(problem_options);
  for (std::size_t k = 0; k + 2 < count; ++k) {
    problem.AddResidualBlock(new AccelerationChange(&boxes[k], p.tau[knots[k + 1]] - p.tau[knots[k]],
                                                    p.tau[knots[k + 2]] - p.tau[knots[k + 1]], 1.0 / largest),
                             nullptr, &z[k], &z[k + 1], &z[k + 2]);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.num_threads = 1;
  solver.max_num_iterations = options.max_iterations;
  // z is O(1): Ceres's default radius (1e4) spends the few iterations on rejected steps.
  solver.initial_trust_region_radius = 1.0;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  // Linear between knots, the refined profile may exceed a node's limits; capping under it
  // (the time-optimal passes) makes it feasible again.
  if (summary.IsSolutionUsable()) {
    std::vector<double> x(nodes);
    for (std::size_t k = 0; k + 1 < count; ++k) {
      const double x0 = boxes[k].value(z[k]), x1 = boxes[k + 1].value(z[k + 1]);
      const double t0 = p.tau[knots[k]], t1 = p.tau[knots[k + 1]];
      for (std::size_t j = knots[k]; j <= knots[k + 1]; ++j) x[j] = x0 + (x1 - x0) * (p.tau[j] - t0) / (t1 - t0);
    }
    SpeedProfile capped = timeOptimalProfile(p, x);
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
