#include "framework/smoothing/jerk_refinement.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "framework/smoothing/time_optimal_profile.h"

namespace bboe {

namespace {

// How much more an acceleration overshoot (relative to its limit) costs than the jerk.
constexpr double kPenaltyWeight = 1e3;
// Acceleration bounds below this fraction of their limit at the time-optimal profile get no
// penalty term: inside the box they stay slack, and the capping passes catch any that does not.
constexpr double kActiveFraction = 0.5;
// The refinement keeps time-optimal's travel time bound up to float rounding.
constexpr double kTimeSlack = 1e-9;

double pathAcceleration(double x0, double x1, double dtau) { return (x1 - x0) / (2.0 * dtau); }

// Each squared speed lives in its box [low, high] through x = low + (high - low)(1 + tanh z)/2,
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

// One block per interval j (nodes j, j+1, j+2): the change of path acceleration into interval
// j+1, and the penalties of interval j's near-active acceleration bounds (and of interval j+1's
// in the last block), so Ceres evaluates few, dense blocks.
class IntervalCost final : public ceres::CostFunction {
 public:
  // At most this many acceleration bounds per interval (two ends, up to four channels).
  static constexpr std::size_t kMaxBounds = 8;
  using Bounds = std::array<AccelerationBound, kMaxBounds>;

  IntervalCost(const Box* boxes, double dtau0, double dtau1, double jerk_scale, const Bounds& first,
               std::size_t first_count, const Bounds& second, std::size_t second_count)
      : boxes_(boxes),
        w0_(jerk_scale / (2.0 * dtau0)),
        w1_(jerk_scale / (2.0 * dtau1)),
        first_(first),
        second_(second),
        first_count_(first_count),
        second_count_(second_count) {
    mutable_parameter_block_sizes()->assign(3, 1);
    set_num_residuals(static_cast<int>(1 + first_count_ + second_count_));
  }

  bool Evaluate(double const* const* z, double* residuals, double** jacobians) const override {
    double x[3], dx[3];
    for (int i = 0; i < 3; ++i) {
      x[i] = boxes_[i].value(z[i][0]);
      dx[i] = boxes_[i].slope(z[i][0]);
    }
    double gradient[1 + 2 * kMaxBounds][3] = {};
    residuals[0] = w1_ * (x[2] - x[1]) - w0_ * (x[1] - x[0]);
    gradient[0][0] = w0_;
    gradient[0][1] = -w0_ - w1_;
    gradient[0][2] = w1_;
    int r = 1;
    auto penalise = [&](const Bounds& bounds, std::size_t count, int a, int b) {
      for (std::size_t i = 0; i < count; ++i) {
        const AccelerationBound& bound = bounds[i];
        const double acc = bound.alpha * x[a] + bound.beta * x[b];
        const double excess = std::abs(acc) - bound.limit;
        const double weight = excess > 0.0 ? kPenaltyWeight / bound.limit : 0.0;
        const double sign = acc < 0.0 ? -1.0 : 1.0;
        residuals[r] = weight * std::max(excess, 0.0);
        gradient[r][a] = weight * sign * bound.alpha;
        gradient[r][b] = weight * sign * bound.beta;
        ++r;
      }
    };
    penalise(first_, first_count_, 0, 1);
    penalise(second_, second_count_, 1, 2);
    if (jacobians != nullptr) {
      for (int i = 0; i < 3; ++i) {
        if (jacobians[i] == nullptr) continue;
        for (int k = 0; k < r; ++k) jacobians[i][k] = gradient[k][i] * dx[i];
      }
    }
    return true;
  }

 private:
  const Box* boxes_;  // the three nodes' boxes
  double w0_, w1_;
  Bounds first_, second_;
  std::size_t first_count_, second_count_;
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
  if (nodes < 3 || options.max_iterations == 0) return result;

  const double slowdown = 1.0 / ((1.0 + options.max_time_increase) * (1.0 + options.max_time_increase));
  std::vector<Box> boxes(nodes);
  for (std::size_t j = 0; j < nodes; ++j) boxes[j] = {optimum[j] * slowdown, optimum[j]};
  // Jerk residuals in units of the largest path acceleration, so the penalties weigh the same
  // on every path.
  double largest = 1e-12;
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    largest = std::max(largest, std::abs(pathAcceleration(optimum[j], optimum[j + 1], p.tau[j + 1] - p.tau[j])));
  }
  // The near-active acceleration bounds of interval j.
  auto activeBounds = [&](std::size_t j, IntervalCost::Bounds& out) {
    std::size_t count = 0;
    forEachAccelerationBound(p, j, [&](const AccelerationBound& b) {
      const double a = b.alpha * optimum[j] + b.beta * optimum[j + 1];
      if (b.limit > 0.0 && std::abs(a) >= kActiveFraction * b.limit && count < out.size()) out[count++] = b;
    });
    return count;
  };
  std::vector<double> z(nodes, 0.0);
  ceres::Problem::Options problem_options;
  problem_options.disable_all_safety_checks = true;  // every block is built right here
  ceres::Problem problem(problem_options);
  IntervalCost::Bounds first{}, second{};
  for (std::size_t j = 0; j + 2 < nodes; ++j) {
    const std::size_t first_count = activeBounds(j, first);
    const std::size_t second_count = j + 3 == nodes ? activeBounds(j + 1, second) : 0;
    problem.AddResidualBlock(new IntervalCost(&boxes[j], p.tau[j + 1] - p.tau[j], p.tau[j + 2] - p.tau[j + 1],
                                              1.0 / largest, first, first_count, second, second_count),
                             nullptr, &z[j], &z[j + 1], &z[j + 2]);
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

  // The penalties leave small overshoots; capping under the refined profile removes them.
  if (summary.IsSolutionUsable()) {
    std::vector<double> x(nodes);
    for (std::size_t j = 0; j < nodes; ++j) x[j] = boxes[j].value(z[j]);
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
