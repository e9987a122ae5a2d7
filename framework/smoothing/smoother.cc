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
#include "framework/smoothing/step_rounding.h"
#include "framework/smoothing/time_optimal_profile.h"
#include "framework/smoothing/velocity_layout.h"
#include "framework/solution/solution_steps.h"
#include "framework/validation/validator.h"

namespace bboe {

namespace {

// Rounding to whole steps is repaired locally (step_rounding.h), up to kMaxRepairs rounds.
// Where the rounded path collides (it samples the input's motion at other instants than the
// input's own checked steps, and second-order paths drift open-loop), the limits near the
// collision are lowered by kCollisionFactor, up to kMaxCollisionRepairs times. Should neither succeed, all limits are lowered by the next
// global margin.
// A step that takes a node's velocity jump also takes some of the acceleration beside it, so
// jump nodes start at this share of the limits (0.5, 0.7 and 1.0 measured on hard, very_hard,
// medium and easy: 0.7 gave the shortest travel times after repair).
constexpr double kJumpShare = 0.7;
constexpr std::array<double, 4> kGlobalMargins = {1.0, 0.8, 0.6, 0.4};
constexpr int kMaxRepairs = 30;
constexpr int kMaxCollisionRepairs = 8;
constexpr double kCollisionFactor = 0.5;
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
                      {"acceleration_margin", r.acceleration_margin},
                      {"repairs", r.repairs},
                      {"jerk_time_optimal", r.jerk_time_optimal},
                      {"jerk_refined", r.jerk_refined},
                      {"collision_repairs", r.collision_repairs}};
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

// The state index of a validation failure: steps before the failing segment plus its step.
std::size_t failedInstant(const Solution& candidate, const ValidationReport& check) {
  std::size_t instant = 0;
  for (int i = 0; i < check.failed_segment; ++i) {
    instant += static_cast<std::size_t>(std::lround(candidate.segments[static_cast<std::size_t>(i)].duration / candidate.dt));
  }
  return instant + static_cast<std::size_t>(std::max(check.failed_step, 0));
}

// Time scaling of a valid solution; `report` already holds the before figures.
SmoothingResult timeScale(const Scenario& scenario, const Solution& input, const SmoothingOptions& options,
                          SmoothingReport report) {
  const System& system = *scenario.system;
  const VelocityLayout layout = velocityLayout(system);
  const InputPath path = unrollSolution(system, input);
  SpeedProblem problem = speedProblemFor(path, layout);
  const StepRounding rounding(system, path, layout);
  SmoothingResult result{input, std::move(report)};
  SmoothingReport& r = result.report;
  if (auto frozen = frozenChannelMoved(problem, layout)) {
    r.message = fmt::format("input unchanged: {}", *frozen);
    return result;
  }
  auto solveTimed = [&](const std::vector<double>* ceiling) {
    return [&r, ceiling](const SpeedProblem& p) {
      const auto started = Clock::now();
      SpeedProfile profile = ceiling ? timeOptimalProfile(p, *ceiling) : timeOptimalProfile(p);
      r.scaling_time_s += secondsSince(started);
      return profile;
    };
  };
  r.time_optimal_travel_time = solveTimed(nullptr)(problem).travel_time;  // full limits, nothing lowered
  std::string last_failure = "no attempt";
  for (double margin : kGlobalMargins) {
    problem.limit_scale.assign(problem.nodes(), margin);
    for (std::size_t j = 0; j < problem.nodes(); ++j) {
      if (problem.rate_in[j] != problem.rate_out[j]) problem.limit_scale[j] *= kJumpShare;
    }
    for (int collision_repair = 0; collision_repair <= kMaxCollisionRepairs; ++collision_repair) {
      std::optional<std::pair<std::size_t, StepTimes>> collision;  // the first candidate's, if any
      // Validates a rounded profile; true when it is the result.
      auto accept = [&](const RoundedProfile& rounded, bool refined) {
        Solution candidate = withControls(input, rounded.controls, system);
        const ValidationReport check = validateSolution(scenario, candidate);
        if (!check.valid) {
          last_failure = fmt::format("the retimed path is not valid ({})", check.verdict);
          if (check.failed_segment >= 0 && !collision) collision.emplace(failedInstant(candidate, check), rounded.times);
          return false;
        }
        const std::vector<double> peaks = peakAccelerations(system, layout, candidate);
        if (!withinLimits(peaks, r.acceleration_limit) || !atRest(velocityHistory(system, layout, candidate))) {
          last_failure = "the retimed path breaks an acceleration limit or does not end at rest";
          return false;
        }
        r.smoothed = true;
        r.refined = refined;
        r.acceleration_margin = margin;
        r.collision_repairs = collision_repair;
        r.refined_travel_time = rounded.profile.travel_time;
        r.peak_acceleration_after = peaks;
        r.travel_time_after = travelTime(candidate);
        r.path_length_after = candidate.cost;
        r.message = fmt::format("smoothed: travel time {:.2f} s -> {:.2f} s (time-optimal {:.2f} s), {} -> {} segments",
                                r.travel_time_before, r.travel_time_after, r.time_optimal_travel_time,
                                input.segments.size(), candidate.segments.size());
        candidate.statistics["smoothing"] = reportToJson(r);
        result.solution = std::move(candidate);
        return true;
      };
      // The refined profile first: refined from the time-optimal one at these limits, then
      // capped and repaired; its bound is the time-optimal travel time at the limits the
      // repair left.
      if (options.refine) {
        RefinedProfile refined = refineProfile(problem, solveTimed(nullptr)(problem), options.refinement);
        r.refinement_time_s += refined.solve_time_s;
        if (refined.improved) {
          const std::vector<double> ceiling = refined.profile.squared_speed;
          SpeedProblem lowered = problem;
          std::optional<RoundedProfile> steps = rounding.withoutOvershoot(lowered, solveTimed(&ceiling), kMaxRepairs, r.repairs);
          if (steps) {
            const SpeedProfile optimal = solveTimed(nullptr)(lowered);
            const double bound = optimal.travel_time * (1.0 + options.refinement.max_time_increase);
            r.jerk_time_optimal = profileJerk(lowered, optimal.squared_speed);
            r.jerk_refined = profileJerk(lowered, steps->profile.squared_speed);
            if (steps->profile.travel_time <= bound * (1.0 + 1e-9) && accept(*steps, true)) return result;
          }
        }
      }
      std::optional<RoundedProfile> optimal = rounding.withoutOvershoot(problem, solveTimed(nullptr), kMaxRepairs, r.repairs);
      if (!optimal) {
        last_failure = "the rounded steps still break an acceleration limit";
        break;
      }
      if (accept(*optimal, false)) return result;
      if (!collision) break;
      // Slower there, the rounded steps stay closer to the input's path.
      lowerLimitsNear(problem, collision->second, collision->first, kCollisionFactor);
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
  SmoothingResult result = timeScale(scenario, path, options, report);
  if (!result.report.smoothed && report.shortcut.applied) {
    // The shortened path could not be scaled (see timeScale): the input without its shortcuts.
    report.shortcut.applied = false;
    report.shortcut.message += "; dropped: " + result.report.message;
    result = timeScale(scenario, input, options, report);
  }
  result.report.smoothing_time_s = secondsSince(started);
  if (!result.report.smoothed) result.solution = input;
  return result;
}

}  // namespace bboe
