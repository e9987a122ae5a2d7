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

// Rounding the profile to whole steps averages each step's velocity, which can add a node's
// velocity jump to a step's acceleration. Where a step overshoots, the limits near it are
// lowered by kRepairFactor and the profile solved again, at most kMaxRepairs times; should the
// result still not validate, all limits are lowered by the next global margin.
constexpr std::array<double, 4> kGlobalMargins = {1.0, 0.8, 0.6, 0.4};
constexpr int kMaxRepairs = 30;
constexpr double kRepairFactor = 0.8;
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

std::vector<double> speedsOf(const SpeedProfile& profile) {
  std::vector<double> speed(profile.squared_speed.size());
  std::transform(profile.squared_speed.begin(), profile.squared_speed.end(), speed.begin(),
                 [](double x) { return std::sqrt(x); });
  return speed;
}

// A profile rounded to whole steps: its times, controls and the step boundaries where a
// velocity changes faster than its channel's limit (history index k: between instants k-1, k).
struct Retimed {
  StepTimes times;
  std::vector<Control> controls;
  std::vector<std::size_t> overshoots;
};

Retimed retime(const System& system, const InputPath& path, const VelocityLayout& layout, const SpeedProblem& problem,
               const SpeedProfile& profile) {
  Retimed r;
  r.times = sampleSteps(problem.tau, speedsOf(profile), path.dt);
  r.controls = retimedControls(system, path, layout, r.times);
  Solution probe;
  probe.dt = path.dt;
  probe.start = path.states.front();
  for (const Control& u : r.controls) probe.segments.push_back({u, path.dt, {}});
  const std::vector<std::vector<double>> history = velocityHistory(system, layout, probe);
  for (std::size_t k = 1; k < history.size(); ++k) {
    for (std::size_t c = 0; c < layout.channels.size(); ++c) {
      const double limit = layout.channels[c].max_acceleration * path.dt * (1.0 + kLimitTolerance);
      if (std::abs(history[k][c] - history[k - 1][c]) > limit) {
        r.overshoots.push_back(k);
        break;
      }
    }
  }
  return r;
}

// Lowers the limits at the nodes whose path stretch the overshooting steps cover.
void lowerLimitsNear(SpeedProblem& problem, const Retimed& r) {
  const std::size_t last = r.times.tau.size() - 1;
  for (std::size_t k : r.overshoots) {
    // Instant k lies between steps k-1 and k (first-order histories start at rest before step 0).
    const double from = r.times.tau[std::min(k >= 2 ? k - 2 : 0, last)];
    const double to = r.times.tau[std::min(k + 1, last)];
    auto first = std::lower_bound(problem.tau.begin(), problem.tau.end(), from);
    auto end = std::upper_bound(problem.tau.begin(), problem.tau.end(), to);
    if (first != problem.tau.begin()) --first;
    if (end != problem.tau.end()) ++end;
    for (auto it = first; it != end; ++it) problem.limit_scale[static_cast<std::size_t>(it - problem.tau.begin())] *= kRepairFactor;
  }
}

// Time scaling of a valid solution; `report` already holds the before figures.
SmoothingResult timeScale(const Scenario& scenario, const Solution& input, const SmoothingOptions& options,
                          SmoothingReport report) {
  const System& system = *scenario.system;
  const VelocityLayout layout = velocityLayout(system);
  const InputPath path = unrollSolution(system, input);
  SpeedProblem problem = speedProblemFor(path, layout);
  SmoothingResult result{input, std::move(report)};
  SmoothingReport& r = result.report;
  if (auto frozen = frozenChannelMoved(problem, layout)) {
    r.message = fmt::format("input unchanged: {}", *frozen);
    return result;
  }
  auto timed = [&](double& total, auto work) {
    const auto started = Clock::now();
    auto value = work();
    total += secondsSince(started);
    return value;
  };
  std::string last_failure = "no attempt";
  for (double margin : kGlobalMargins) {
    problem.limit_scale.assign(problem.nodes(), margin);
    SpeedProfile optimal = timed(r.scaling_time_s, [&] { return timeOptimalProfile(problem); });
    if (margin == kGlobalMargins.front()) r.time_optimal_travel_time = optimal.travel_time;
    Retimed retimed = retime(system, path, layout, problem, optimal);
    for (int repair = 0; repair < kMaxRepairs && !retimed.overshoots.empty(); ++repair) {
      lowerLimitsNear(problem, retimed);
      optimal = timed(r.scaling_time_s, [&] { return timeOptimalProfile(problem); });
      retimed = retime(system, path, layout, problem, optimal);
    }
    if (!retimed.overshoots.empty() || !std::isfinite(optimal.travel_time)) {
      last_failure = "the retimed steps still break an acceleration limit";
      continue;
    }
    // The refined profile first; where its steps overshoot or it does not validate, the
    // time-optimal one.
    std::vector<std::pair<SpeedProfile, Retimed>> candidates;
    if (options.refine) {
      RefinedProfile refined = refineProfile(problem, optimal, options.refinement);
      r.refinement_time_s += refined.solve_time_s;
      if (refined.improved) {
        // The same repair, capping under the refined profile instead of solving again.
        Retimed steps = retime(system, path, layout, problem, refined.profile);
        for (int repair = 0; repair < kMaxRepairs && !steps.overshoots.empty(); ++repair) {
          lowerLimitsNear(problem, steps);
          refined.profile = timed(r.scaling_time_s, [&] { return timeOptimalProfile(problem, refined.profile.squared_speed); });
          steps = retime(system, path, layout, problem, refined.profile);
        }
        const double bound = optimal.travel_time * (1.0 + options.refinement.max_time_increase) * (1.0 + 1e-9);
        if (steps.overshoots.empty() && refined.profile.travel_time <= bound) {
          candidates.emplace_back(std::move(refined.profile), std::move(steps));
        }
      }
    }
    candidates.emplace_back(std::move(optimal), std::move(retimed));
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const auto& [profile, steps] = candidates[i];
      Solution candidate = withControls(input, steps.controls, system);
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
      r.refined = options.refine && candidates.size() == 2 && i == 0;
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
