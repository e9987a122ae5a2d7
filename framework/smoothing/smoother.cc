#include "framework/smoothing/smoother.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>

#include "framework/core/input_error.h"
#include "framework/smoothing/input_path.h"
#include "framework/smoothing/retiming.h"
#include "framework/smoothing/speed_profile.h"
#include "framework/smoothing/time_optimal_profile.h"
#include "framework/smoothing/velocity_layout.h"
#include "framework/solution/solution_steps.h"
#include "framework/validation/validator.h"

namespace bboe {

namespace {

// Rounding the profile to whole steps averages each step's velocity, which can add up to one
// step's jump to an acceleration; each retry solves for a smaller fraction of the limits.
constexpr std::array<double, 6> kAccelerationMargins = {1.0, 0.95, 0.85, 0.7, 0.5, 0.3};
// Float slack when checking the re-integrated accelerations against the limits.
constexpr double kLimitTolerance = 1e-9;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A channel whose limit is zero may never change, so a path that moves it cannot be followed.
std::optional<std::string> frozenChannelMoved(const SpeedProblem& problem, const VelocityLayout& layout) {
  for (std::size_t c = 0; c < layout.channels.size(); ++c) {
    if (layout.channels[c].max_acceleration > 0.0) continue;
    for (std::size_t j = 0; j < problem.nodes(); ++j) {
      if (problem.rate_in[j][c] != 0.0 || problem.rate_out[j][c] != 0.0) {
        return fmt::format("the model allows no acceleration of {}, and the path changes it", layout.channels[c].name);
      }
    }
  }
  return std::nullopt;
}

bool withinLimits(const std::vector<double>& peaks, const std::vector<double>& limits) {
  for (std::size_t c = 0; c < peaks.size(); ++c) {
    if (peaks[c] > limits[c] * (1.0 + kLimitTolerance)) return false;
  }
  return true;
}

// The robot is at rest at both ends: first-order velocity histories are so by construction,
// second-order ones are checked at their first and last state.
bool atRest(const std::vector<std::vector<double>>& history) {
  auto still = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::abs(x) <= kLimitTolerance; });
  };
  return still(history.front()) && still(history.back());
}

nlohmann::json reportToJson(const SmoothingReport& r) {
  nlohmann::json j = {{"travel_time_before", r.travel_time_before},
                      {"travel_time_after", r.travel_time_after},
                      {"time_optimal_travel_time", r.time_optimal_travel_time},
                      {"refined_travel_time", r.refined_travel_time},
                      {"refined", r.refined},
                      {"path_length_before", r.path_length_before},
                      {"path_length_after", r.path_length_after},
                      {"channels", r.channels},
                      {"acceleration_limit", r.acceleration_limit},
                      {"peak_acceleration_before", r.peak_acceleration_before},
                      {"peak_acceleration_after", r.peak_acceleration_after},
                      {"acceleration_margin", r.acceleration_margin}};
  if (r.shortcut.attempts > 0 || !r.shortcut.message.empty()) {
    j["shortcut"] = {{"applied", r.shortcut.applied},
                     {"attempts", r.shortcut.attempts},
                     {"accepted", r.shortcut.accepted},
                     {"budget_exhausted", r.shortcut.budget_exhausted},
                     {"path_length_before", r.shortcut.path_length_before},
                     {"path_length_after", r.shortcut.path_length_after}};
  }
  return j;
}

// Time scaling of a valid solution; `report` already holds the before figures.
SmoothingResult timeScale(const Scenario& scenario, const Solution& input, const SmoothingOptions& options,
                          SmoothingReport report) {
  const System& system = *scenario.system;
  const VelocityLayout layout = velocityLayout(system);
  const InputPath path = unrollSolution(system, input);
  const SpeedProblem problem = speedProblemFor(path, layout);
  SmoothingResult result{input, std::move(report)};
  SmoothingReport& r = result.report;
  if (auto frozen = frozenChannelMoved(problem, layout)) {
    r.message = fmt::format("input unchanged: {}", *frozen);
    return result;
  }
  std::string last_failure = "no attempt";
  for (double margin : kAccelerationMargins) {
    const auto scaling_started = Clock::now();
    const SpeedProfile optimal = timeOptimalProfile(problem, margin);
    r.scaling_time_s += secondsSince(scaling_started);
    if (margin == kAccelerationMargins.front()) r.time_optimal_travel_time = optimal.travel_time;
    if (!std::isfinite(optimal.travel_time)) {
      last_failure = "the time-optimal profile stops on the path";
      continue;
    }
    // The refined profile first; where it cannot be followed, the time-optimal one at this margin.
    std::vector<std::pair<SpeedProfile, bool>> profiles;
    if (options.refine) {
      RefinedProfile refined = refineProfile(problem, optimal, margin, options.refinement);
      r.refinement_time_s += refined.solve_time_s;
      if (refined.improved) profiles.emplace_back(std::move(refined.profile), true);
    }
    profiles.emplace_back(optimal, false);
    for (const auto& [profile, is_refined] : profiles) {
      std::vector<double> speed(profile.squared_speed.size());
      std::transform(profile.squared_speed.begin(), profile.squared_speed.end(), speed.begin(),
                     [](double x) { return std::sqrt(x); });
      const StepTimes times = sampleSteps(problem.tau, speed, path.dt);
      Solution candidate = withControls(input, retimedControls(system, path, layout, times), system);
      const ValidationReport check = validateSolution(scenario, candidate);
      if (!check.valid) {
        last_failure = fmt::format("the retimed path is not valid ({})", check.verdict);
        continue;
      }
      const std::vector<double> peaks = peakAccelerations(system, layout, candidate);
      if (!withinLimits(peaks, r.acceleration_limit) || !atRest(velocityHistory(system, layout, candidate))) {
        last_failure = "the retimed path breaks an acceleration limit or does not end at rest";
        continue;
      }
      r.smoothed = true;
      r.refined = is_refined;
      r.acceleration_margin = margin;
      r.refined_travel_time = profile.travel_time;
      r.peak_acceleration_after = peaks;
      r.travel_time_after = travelTime(candidate);
      r.path_length_after = candidate.cost;
      r.message = fmt::format("smoothed: travel time {:.2f} s -> {:.2f} s (time-optimal {:.2f} s), {} -> {} segments",
                              r.travel_time_before, r.travel_time_after, r.time_optimal_travel_time,
                              input.segments.size(), candidate.segments.size());
      candidate.statistics["smoothing"] = reportToJson(r);
      result.solution = std::move(candidate);
      return result;
    }
  }
  r.message = fmt::format("input unchanged: {}", last_failure);
  return result;
}

}  // namespace

void SmoothingOptions::check(const std::string& source) const {
  shortcuts.check(source);
  if (!std::isfinite(refinement.max_time_increase) || refinement.max_time_increase < 0.0) {
    throw InputError(source, "max_time_increase", "expected a non-negative fraction");
  }
  if (refinement.max_iterations < 0) throw InputError(source, "refine_iterations", "expected a non-negative count");
}

SmoothingResult smoothSolution(const Scenario& scenario, const Solution& input, const SmoothingOptions& options) {
  SmoothingReport report;
  const ValidationReport input_check = validateSolution(scenario, input);
  if (!input_check.valid) {
    report.message = fmt::format("input unchanged: the input is not valid ({})", input_check.verdict);
    return {input, report};
  }
  const System& system = *scenario.system;
  const VelocityLayout layout = velocityLayout(system);
  for (const VelocityChannel& ch : layout.channels) {
    report.channels.push_back(ch.name);
    report.acceleration_limit.push_back(ch.max_acceleration);
  }
  report.travel_time_before = travelTime(input);
  report.path_length_before = input.cost;
  report.peak_acceleration_before = peakAccelerations(system, layout, input);

  Solution path = input;
  if (options.shortcut) {
    ShortcutResult shortened = shortcutSolution(scenario, input, options.shortcuts);
    report.shortcut = shortened.report;
    path = std::move(shortened.solution);
  }
  const auto started = Clock::now();
  SmoothingResult result = timeScale(scenario, path, options, std::move(report));
  result.report.smoothing_time_s = secondsSince(started);
  if (!result.report.smoothed) result.solution = input;
  return result;
}

}  // namespace bboe
