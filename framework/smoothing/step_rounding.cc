#include "framework/smoothing/step_rounding.h"

#include <algorithm>
#include <cmath>

namespace bboe {

namespace {

// Float slack when comparing a step's velocity change with its limit.
constexpr double kLimitTolerance = 1e-9;
// An overshoot by ratio rho lowers the limits by this over rho (and at least by kMaxFactor),
// so that most are repaired in one round.
constexpr double kRepairHeadroom = 0.95;
constexpr double kMaxFactor = 0.9;

std::vector<double> speedsOf(const SpeedProfile& profile) {
  std::vector<double> speed(profile.squared_speed.size());
  std::transform(profile.squared_speed.begin(), profile.squared_speed.end(), speed.begin(),
                 [](double x) { return std::sqrt(x); });
  return speed;
}

}  // namespace

RoundedProfile StepRounding::round(const SpeedProblem& problem, SpeedProfile profile) const {
  RoundedProfile r;
  r.times = sampleSteps(problem.tau, speedsOf(profile), path_.dt);
  r.controls = retimedControls(system_, path_, layout_, r.times);
  r.profile = std::move(profile);
  Solution probe;
  probe.dt = path_.dt;
  probe.start = path_.states.front();
  for (const Control& u : r.controls) probe.segments.push_back({u, path_.dt, {}});
  const std::vector<std::vector<double>> history = velocityHistory(system_, layout_, probe);
  for (std::size_t k = 1; k < history.size(); ++k) {
    double worst = 0.0;
    for (std::size_t c = 0; c < layout_.channels.size(); ++c) {
      const double limit = layout_.channels[c].max_acceleration * path_.dt;
      worst = std::max(worst, std::abs(history[k][c] - history[k - 1][c]) / limit);
    }
    if (worst > 1.0 + kLimitTolerance) r.overshoots.push_back({k, worst});
  }
  return r;
}

std::optional<RoundedProfile> StepRounding::withoutOvershoot(
    SpeedProblem& problem, const std::function<SpeedProfile(const SpeedProblem&)>& solve, int max_repairs,
    int& repairs) const {
  RoundedProfile rounded = round(problem, solve(problem));
  while (!rounded.overshoots.empty()) {
    if (repairs >= max_repairs) return std::nullopt;
    ++repairs;
    for (const StepOvershoot& o : rounded.overshoots) {
      lowerLimitsNear(problem, rounded.times, o.instant, std::min(kMaxFactor, kRepairHeadroom / o.ratio));
    }
    rounded = round(problem, solve(problem));
  }
  if (!std::isfinite(rounded.profile.travel_time)) return std::nullopt;
  return rounded;
}

void lowerLimitsNear(SpeedProblem& problem, const StepTimes& times, std::size_t instant, double factor) {
  if (problem.limit_scale.empty()) problem.limit_scale.assign(problem.nodes(), 1.0);
  const std::size_t last = times.tau.size() - 1;
  const double from = times.tau[std::min(instant >= 2 ? instant - 2 : 0, last)];
  const double to = times.tau[std::min(instant + 1, last)];
  auto first = std::lower_bound(problem.tau.begin(), problem.tau.end(), from);
  auto end = std::upper_bound(problem.tau.begin(), problem.tau.end(), to);
  if (first != problem.tau.begin()) --first;
  if (end != problem.tau.end()) ++end;
  for (auto it = first; it != end; ++it) {
    problem.limit_scale[static_cast<std::size_t>(it - problem.tau.begin())] *= factor;
  }
}

}  // namespace bboe
