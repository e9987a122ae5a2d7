#include "framework/smoothing/time_optimal_profile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "framework/smoothing/input_path.h"
#include "framework/smoothing/jerk_refinement.h"
#include "framework/smoothing/speed_profile.h"

namespace bboe {
namespace {

constexpr double kDt = 0.1;

// Velocity channels 0, 1, ... with bounds [-bound, bound] and the given acceleration limits.
VelocityLayout layoutOf(bool in_state, double bound, const std::vector<double>& max_acceleration) {
  VelocityLayout layout;
  layout.in_state = in_state;
  for (std::size_t c = 0; c < max_acceleration.size(); ++c) {
    layout.channels.push_back({"c" + std::to_string(c), static_cast<int>(c), -bound, bound, max_acceleration[c]});
  }
  return layout;
}

Eigen::VectorXd vectorOf(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// A first-order path: per input step, the channels' velocities (the controls), at rest
// before and after; velocity bounds [-bound, bound] on every channel.
SpeedProblem firstOrderProblem(const std::vector<std::vector<double>>& steps, double bound,
                               const std::vector<double>& max_acceleration) {
  InputPath path;
  path.dt = kDt;
  for (const std::vector<double>& u : steps) path.controls.push_back(vectorOf(u));
  return speedProblemFor(path, layoutOf(false, bound, max_acceleration));
}

// The fastest motion over `distance` from v0 back to v0 under |a| <= a_max, |v| <= v_max.
double bangBangTime(double distance, double v0, double v_max, double a_max) {
  const double ramp = (v_max * v_max - v0 * v0) / a_max;  // both ramps' distance
  if (distance >= ramp) return 2.0 * (v_max - v0) / a_max + (distance - ramp) / v_max;
  const double peak = std::sqrt(v0 * v0 + a_max * distance);
  return 2.0 * (peak - v0) / a_max;
}

// A straight drive at 0.5 m/s for 8 s (4 m), limits 0.5 m/s and 0.25 m/s^2. The path starts
// with a one-step jump allowance (0.25 * 0.1 m/s), as the step discretisation allows.
TEST(TimeOptimalProfile, StraightLineMatchesTheClosedFormBangBangTime) {
  const double a = 0.25, v_max = 0.5;
  for (int steps : {10, 40, 80, 200}) {
    const SpeedProblem p = firstOrderProblem(std::vector<std::vector<double>>(steps, {0.5}), v_max, {a});
    const SpeedProfile profile = timeOptimalProfile(p);
    const double expected = bangBangTime(0.5 * steps * kDt, a * kDt, v_max, a);
    // The profile keeps dx/dtau constant per interval, so a switch inside one costs a little.
    EXPECT_GE(profile.travel_time, expected * (1.0 - 1e-9)) << steps;
    EXPECT_LE(profile.travel_time, expected * 1.002) << steps;
    EXPECT_LE(worstAccelerationRatio(p, profile.squared_speed), 1.0 + 1e-9);
  }
}

// An arc at v = 0.2 m/s, w = 0.5 rad/s for 6 s: the angular limit binds (0.25 rad/s^2 against
// the linear channel's 0.25 m/s^2 at 0.4 of the rate), so the time is the angle's bang-bang.
TEST(TimeOptimalProfile, ArcMatchesTheClosedFormUnderTheAngularLimit) {
  const double alpha = 0.25, w_max = 0.5;
  const SpeedProblem p = firstOrderProblem(std::vector<std::vector<double>>(60, {0.2, 0.5}), 0.5, {0.25, alpha});
  const SpeedProfile profile = timeOptimalProfile(p);
  const double expected = bangBangTime(0.5 * 6.0, alpha * kDt, w_max, alpha);
  EXPECT_GE(profile.travel_time, expected * (1.0 - 1e-9));
  EXPECT_LE(profile.travel_time, expected * 1.002);
}

TEST(TimeOptimalProfile, EveryLimitHoldsAndTheEndsAreWithinOneStepOfRest) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> rate(-0.5, 0.5);
  std::vector<std::vector<double>> steps;
  for (int k = 0; k < 300; ++k) steps.push_back({rate(rng), rate(rng)});
  const SpeedProblem p = firstOrderProblem(steps, 0.5, {0.25, 0.25});
  const SpeedProfile profile = timeOptimalProfile(p);
  EXPECT_LE(worstAccelerationRatio(p, profile.squared_speed), 1.0 + 1e-9);
  for (std::size_t j = 0; j < p.nodes(); ++j) {
    EXPECT_LE(profile.squared_speed[j], maxSquaredSpeed(p, j) * (1.0 + 1e-12)) << j;
  }
  // The first and last velocities are reached from and left to rest within one step.
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_LE(std::abs(p.rate_out[0][c]) * std::sqrt(profile.squared_speed.front()), 0.25 * kDt * (1 + 1e-9));
    EXPECT_LE(std::abs(p.rate_in.back()[c]) * std::sqrt(profile.squared_speed.back()), 0.25 * kDt * (1 + 1e-9));
  }
}

// An independent reference: dynamic programming over a fine grid of squared speeds per node.
// Its acceleration test samples a(tau) = rate'(tau) x + rate(tau) x'/2 inside each interval
// rather than using the passes' end-point inequalities, and its caps come from the bounds.
double bruteForceTime(const SpeedProblem& p, double bound, int levels) {
  const std::size_t n = p.nodes();
  std::vector<double> cap(n);
  for (std::size_t j = 0; j < n; ++j) {
    double speed = 20.0;
    for (std::size_t c = 0; c < p.channels(); ++c) {
      for (double r : {p.rate_in[j][c], p.rate_out[j][c]}) {
        if (r != 0.0) speed = std::min(speed, bound / std::abs(r));
      }
      const double jump = std::abs(p.rate_out[j][c] - p.rate_in[j][c]);
      if (jump > 0.0) speed = std::min(speed, p.max_acceleration[c] * p.dt / jump);
    }
    cap[j] = speed * speed;
  }
  auto feasible = [&](std::size_t j, double x0, double x1) {
    const double dtau = p.tau[j + 1] - p.tau[j];
    const double slope = (x1 - x0) / dtau;
    for (std::size_t c = 0; c < p.channels(); ++c) {
      const double r0 = p.rate_out[j][c], r1 = p.rate_in[j + 1][c];
      for (double f = 0.0; f <= 1.0; f += 0.25) {
        const double r = r0 + f * (r1 - r0), x = x0 + f * (x1 - x0);
        const double a = (r1 - r0) / dtau * x + r * slope / 2.0;
        if (std::abs(a) > p.max_acceleration[c] * (1.0 + 1e-12)) return false;
      }
    }
    return true;
  };
  const double inf = std::numeric_limits<double>::infinity();
  // Levels uniform in speed, so slow nodes are resolved as finely as fast ones.
  auto level = [&](std::size_t j, int g) {
    const double speed = std::sqrt(cap[j]) * g / levels;
    return speed * speed;
  };
  std::vector<double> best(levels + 1, inf), next(levels + 1);
  for (int g = 1; g <= levels; ++g) best[g] = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    std::fill(next.begin(), next.end(), inf);
    for (int g0 = 0; g0 <= levels; ++g0) {
      if (best[g0] == inf) continue;
      const double x0 = level(j, g0);
      for (int g1 = 0; g1 <= levels; ++g1) {
        const double x1 = level(j + 1, g1);
        if (x0 + x1 == 0.0 || !feasible(j, x0, x1)) continue;
        const double t = best[g0] + 2.0 * (p.tau[j + 1] - p.tau[j]) / (std::sqrt(x0) + std::sqrt(x1));
        next[g1] = std::min(next[g1], t);
      }
    }
    best.swap(next);
  }
  return *std::min_element(best.begin(), best.end());
}

TEST(TimeOptimalProfile, MatchesABruteForceDynamicProgramOnSmallPaths) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> rate(-0.5, 0.5);
  for (int trial = 0; trial < 6; ++trial) {
    // First-order: random controls, each held for 1-3 steps.
    std::vector<std::vector<double>> steps;
    while (steps.size() < 14) {
      const std::vector<double> u = {rate(rng), rate(rng)};
      const int hold = 1 + static_cast<int>(rng() % 3);
      for (int k = 0; k < hold; ++k) steps.push_back(u);
    }
    const SpeedProblem p = firstOrderProblem(steps, 0.5, {0.25, 0.25});
    const double passes = timeOptimalProfile(p).travel_time;
    const double reference = bruteForceTime(p, 0.5, 600);
    EXPECT_LE(passes, reference * (1.0 + 1e-9)) << trial;  // nothing feasible is faster
    EXPECT_LE(reference, passes * 1.01) << trial;           // and the grid converges to it
  }
}

// Second-order: the velocity is a state, linear along each step, continuous at the nodes.
TEST(TimeOptimalProfile, MatchesABruteForceDynamicProgramOnASecondOrderPath) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> accel(-0.25, 0.25);
  // States of the velocities alone: (v, w) before the first step and after every step.
  InputPath path;
  path.dt = kDt;
  std::vector<double> v = {0.0, 0.0};
  path.states.push_back(vectorOf(v));
  for (int k = 0; k < 16; ++k) {
    const double a0 = k < 8 ? 0.25 : accel(rng), a1 = accel(rng);
    path.controls.push_back(vectorOf({a0, a1}));
    v = {std::clamp(v[0] + a0 * kDt, -0.5, 0.5), std::clamp(v[1] + a1 * kDt, -0.5, 0.5)};
    path.states.push_back(vectorOf(v));
  }
  const SpeedProblem p = speedProblemFor(path, layoutOf(true, 0.5, {0.25, 0.25}));
  const double passes = timeOptimalProfile(p).travel_time;
  const double reference = bruteForceTime(p, 0.5, 1500);
  EXPECT_LE(passes, reference * (1.0 + 1e-9));
  EXPECT_LE(reference, passes * 1.01);
}

TEST(JerkRefinement, StaysWithinTheTimeBoundAndEveryLimitAndIsSmoother) {
  const SpeedProblem p = firstOrderProblem(std::vector<std::vector<double>>(200, {0.5, 0.1}), 0.5, {0.25, 0.25});
  const SpeedProfile optimal = timeOptimalProfile(p);
  const RefinedProfile refined = refineProfile(p, optimal, JerkRefinementOptions{0.05, 25});
  ASSERT_TRUE(refined.improved);
  EXPECT_LE(refined.profile.travel_time, optimal.travel_time * 1.05 * (1.0 + 1e-9));
  EXPECT_GE(refined.profile.travel_time, optimal.travel_time * (1.0 - 1e-12));
  EXPECT_LE(worstAccelerationRatio(p, refined.profile.squared_speed), 1.0 + 1e-9);
  EXPECT_LT(refined.jerk_after, refined.jerk_before);
}

TEST(JerkRefinement, ZeroIncreaseKeepsTheTimeOptimalProfile) {
  const SpeedProblem p = firstOrderProblem(std::vector<std::vector<double>>(50, {0.5, 0.0}), 0.5, {0.25, 0.25});
  const SpeedProfile optimal = timeOptimalProfile(p);
  const RefinedProfile refined = refineProfile(p, optimal, JerkRefinementOptions{0.0, 25});
  EXPECT_NEAR(refined.profile.travel_time, optimal.travel_time, optimal.travel_time * 1e-9);
}

}  // namespace
}  // namespace bboe
