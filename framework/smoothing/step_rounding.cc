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
  r.times = sampleSteps(problem.tau, speedsOf(profile), path_.dt, runs_);
  r.controls = retimedControls(system_, path_, layout_, r.times);
  r.profile = std::move(profile);
  // The velocity change of every channel across every step boundary: first-order controls are
  // the velocities (at rest before and after); second-order ones the accelerations.
  const std::size_t channels = layout_.channels.size();
  auto velocity = [&](std::size_t step, std::size_t c) {
    return step == 0 || step > r.controls.size() ? 0.0 : r.controls[step - 1][layout_.channels[c].index];
  };
  const std::size_t instants = layout_.in_state ? r.controls.size() : r.controls.size() + 1;
  for (std::size_t k = 1; k <= instants; ++k) {
    double worst = 0.0;
    for (std::size_t c = 0; c < channels; ++c) {
      const double limit = layout_.channels[c].max_acceleration * path_.dt;
      const double change = layout_.in_state ? r.controls[k - 1][static_cast<int>(c)] * path_.dt
                                             : velocity(k, c) - velocity(k - 1, c);
      worst = std::max(worst, std::abs(change) / limit);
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
