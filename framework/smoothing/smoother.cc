#include "framework/smoothing/smoother.h"

#include "framework/solution/solution_steps.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "framework/smoothing/input_path.h"
#include "framework/smoothing/retiming.h"
#include "framework/smoothing/speed_profile.h"
#include "framework/smoothing/velocity_layout.h"
#include "framework/validation/validator.h"

namespace bboe {

namespace {

// The profile treats acceleration limits as penalties and the steps sample it, so a result may
// overshoot a little; each retry solves for a smaller fraction of the limits.
constexpr std::array<double, 5> kAccelerationMargins = {0.95, 0.85, 0.7, 0.5, 0.3};
// Float slack when checking the re-integrated accelerations against the limits.
constexpr double kLimitTolerance = 1e-9;

// The input's solution with its path replaced by these per-step controls, re-integrated.
Solution integrate(const System& system, const Solution& input, const std::vector<Control>& controls) {
  Solution out = input;
  Solution path = solutionFromControls(input.start, controls, system, input.scenario);
  out.segments = std::move(path.segments);
  out.cost = path.cost;
  return out;
}

// A channel whose limit is zero may never change, so a path that moves it cannot be followed.
std::optional<std::string> frozenChannelMoved(const SpeedProblem& problem, const VelocityLayout& layout) {
  for (std::size_t c = 0; c < layout.channels.size(); ++c) {
    if (layout.channels[c].max_acceleration > 0.0) continue;
    for (std::size_t j = 0; j < problem.tau.size(); ++j) {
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
  return {{"travel_time_before", r.travel_time_before}, {"travel_time_after", r.travel_time_after},
          {"path_length_before", r.path_length_before}, {"path_length_after", r.path_length_after},
          {"channels", r.channels},
          {"acceleration_limit", r.acceleration_limit},
          {"peak_acceleration_before", r.peak_acceleration_before},
          {"peak_acceleration_after", r.peak_acceleration_after},
          {"acceleration_margin", r.acceleration_margin}};
}

}  // namespace

SmoothingResult smoothSolution(const Scenario& scenario, const Solution& input) {
  SmoothingResult result{input, {}};
  SmoothingReport& report = result.report;
  const ValidationReport input_check = validateSolution(scenario, input);
  if (!input_check.valid) {
    report.message = fmt::format("input unchanged: the input is not valid ({})", input_check.verdict);
    return result;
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

  const InputPath path = unrollSolution(system, input);
  const SpeedProblem problem = speedProblemFor(path, layout);
  if (auto frozen = frozenChannelMoved(problem, layout)) {
    report.message = fmt::format("input unchanged: {}", *frozen);
    return result;
  }
  std::string last_failure = "no attempt";
  for (double margin : kAccelerationMargins) {
    const SpeedProfile profile = solveSpeedProfile(problem, margin);
    report.solve_time_s += profile.solve_time_s;
    if (!profile.converged) {
      last_failure = fmt::format("Ceres failed: {}", profile.message);
      continue;
    }
    const StepTimes times = sampleSteps(problem.tau, profile.speed, path.dt);
    Solution candidate = integrate(system, input, retimedControls(system, path, layout, times));
    const ValidationReport check = validateSolution(scenario, candidate);
    if (!check.valid) {
      last_failure = fmt::format("the retimed path is not valid ({})", check.verdict);
      continue;
    }
    const std::vector<double> peaks = peakAccelerations(system, layout, candidate);
    if (!withinLimits(peaks, report.acceleration_limit) || !atRest(velocityHistory(system, layout, candidate))) {
      last_failure = "the retimed path breaks an acceleration limit or does not end at rest";
      continue;
    }
    report.smoothed = true;
    report.acceleration_margin = margin;
    report.peak_acceleration_after = peaks;
    report.travel_time_after = travelTime(candidate);
    report.path_length_after = candidate.cost;
    report.message = fmt::format("smoothed: travel time {:.2f} s -> {:.2f} s, {} -> {} segments",
                                 report.travel_time_before, report.travel_time_after, input.segments.size(),
                                 candidate.segments.size());
    candidate.statistics["smoothing"] = reportToJson(report);
    result.solution = std::move(candidate);
    return result;
  }
  report.message = fmt::format("input unchanged: {}", last_failure);
  return result;
}

}  // namespace bboe
