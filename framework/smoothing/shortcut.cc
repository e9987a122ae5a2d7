#include "framework/smoothing/shortcut.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "framework/core/input_error.h"
#include "framework/solution/solution_steps.h"
#include "framework/steering/optimized_steer.h"
#include "framework/validation/validator.h"
#include "framework/world/state_validity_checker.h"

namespace bboe {

namespace {

// A shortcut must shorten the path by more than float noise to be worth taking.
constexpr double kMinGain = 1e-6;
// An optimised steer spans at most this many steps (its cost grows with the square), takes
// kOptimizedTimeShare of the stretch's steps, and must end this close to the path state it
// rejoins (system distance); the rest is re-integrated from where it really ends.
constexpr std::size_t kMaxOptimizedStretch = 40;
constexpr double kOptimizedTimeShare = 0.6;
constexpr int kOptimizedIterations = 30;
// Ceres's time limit for an unbounded budget: its iteration count alone ends a solve.
constexpr double kNoSolverTimeLimit = 1e9;
constexpr double kJoinTolerance = 1e-3;

// The path as per-step controls and the states they pass through, with its length so far.
class SteppedPath {
 public:
  SteppedPath(const System& system, const Solution& solution)
      : controls_(stepControls(solution, system)),
        states_(stepStates(solution.start, controls_, system)),
        length_(prefixLengths(system, states_)) {}

  std::size_t steps() const { return controls_.size(); }
  const State& state(std::size_t k) const { return states_[k]; }
  double length(std::size_t from, std::size_t to) const { return length_[to] - length_[from]; }
  double length() const { return length_.back(); }
  const std::vector<Control>& controls() const { return controls_; }

  // Replaces steps [i, j) by `replacement`, then re-integrates everything after it; false (the
  // path unchanged) when a state on the way is invalid, the end misses the goal, or the path
  // is not shorter.
  bool splice(std::size_t i, std::size_t j, const std::vector<Control>& replacement, const Scenario& scenario,
              const StateValidityChecker& checker, ValidityWorkspace& ws) {
    const System& system = checker.system();
    std::vector<Control> controls(controls_.begin(), controls_.begin() + static_cast<long>(i));
    controls.insert(controls.end(), replacement.begin(), replacement.end());
    controls.insert(controls.end(), controls_.begin() + static_cast<long>(j), controls_.end());
    std::vector<State> states(states_.begin(), states_.begin() + static_cast<long>(i) + 1);
    states.reserve(controls.size() + 1);
    for (std::size_t k = i; k < controls.size(); ++k) {
      State next = system.step(states.back(), controls[k]);
      if (!checker.isValidStep(states.back(), controls[k], next, ws)) return false;
      states.push_back(std::move(next));
    }
    if (!scenario.goal.contains(states.back())) return false;
    std::vector<double> length = prefixLengths(system, states);
    if (length.back() + kMinGain >= this->length()) return false;  // an optimised steer may wander
    controls_ = std::move(controls);
    states_ = std::move(states);
    length_ = std::move(length);
    return true;
  }

 private:
  // [k]: the (x, y) length up to state k.
  static std::vector<double> prefixLengths(const System& system, const std::vector<State>& states) {
    std::vector<double> length(1, 0.0);
    for (std::size_t k = 0; k + 1 < states.size(); ++k) length.push_back(length.back() + system.positionDistance(states[k], states[k + 1]));
    return length;
  }

  std::vector<Control> controls_;
  std::vector<State> states_;
  std::vector<double> length_;  // length_[k]: the (x, y) length up to state k
};

// The replacement's own steps, each sweep checked.
bool replacementValid(const StateValidityChecker& checker, const State& from, const std::vector<Control>& controls,
                      ValidityWorkspace& ws) {
  State x = from;
  for (const Control& u : controls) {
    State next = checker.system().step(x, u);
    if (!checker.isValidStep(x, u, next, ws)) return false;
    x = std::move(next);
  }
  return true;
}

}  // namespace

void ShortcutOptions::check(const std::string& source) const {
  if (!(time_budget_s > 0.0)) {  // infinity allowed: attempts alone end the search
    throw InputError(source, "shortcut_time", fmt::format("expected a positive number of seconds, got {}", time_budget_s));
  }
  if (max_attempts < 0) throw InputError(source, "shortcut_attempts", "expected a non-negative count");
}

ShortcutResult shortcutSolution(const Scenario& scenario, const Solution& input, const ShortcutOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  ShortcutResult result{input, {}};
  ShortcutReport& report = result.report;
  report.path_length_before = report.path_length_after = input.cost;
  const System& system = *scenario.system;
  const ValidationReport input_check = validateSolution(scenario, input);
  if (!input_check.valid) {
    report.message = fmt::format("no shortcut: the input is not valid ({})", input_check.verdict);
    return result;
  }
  SteppedPath path(system, input);
  const bool exact = path.steps() >= 2 && system.exactSteer(path.state(0), path.state(path.steps())).has_value();
  const int attempts = exact ? options.max_attempts : options.max_optimized_attempts;
  const StateValidityChecker checker(system, scenario.world);
  ValidityWorkspace ws;
  std::mt19937_64 rng(options.seed);
  for (; report.attempts < attempts; ++report.attempts) {
    if (elapsed() > options.time_budget_s) {
      report.budget_exhausted = true;
      break;
    }
    const std::size_t n = path.steps();
    if (n < 3) break;
    // A stretch [i, j) of at least two steps, uniformly among them (shorter for optimised steers).
    const std::size_t i = std::uniform_int_distribution<std::size_t>(0, n - 2)(rng);
    const std::size_t longest = exact ? n : std::min(n, i + kMaxOptimizedStretch);
    const std::size_t j = std::uniform_int_distribution<std::size_t>(i + 2, longest)(rng);
    const State& from = path.state(i);
    const State& to = path.state(j);
    if (system.positionDistance(from, to) + kMinGain >= path.length(i, j)) continue;
    std::optional<std::vector<Control>> steer;
    if (exact) {
      steer = system.exactSteer(from, to);
    } else {
      const int steps = std::max(1, static_cast<int>(std::lround(kOptimizedTimeShare * static_cast<double>(j - i))));
      OptimizedSteer optimized = optimizeSteer(system, from, to, {steps, kOptimizedIterations, std::min(options.time_budget_s, kNoSolverTimeLimit)});
      if (optimized.error <= kJoinTolerance) steer = std::move(optimized.controls);
    }
    if (!steer || !replacementValid(checker, from, *steer, ws)) continue;
    if (path.splice(i, j, *steer, scenario, checker, ws)) ++report.accepted;
  }
  report.time_s = elapsed();
  if (report.accepted == 0) {
    report.message = fmt::format("no shortcut: none of {} attempts shortened the path", report.attempts);
    return result;
  }
  Solution candidate = withControls(input, path.controls(), system);
  const ValidationReport check = validateSolution(scenario, candidate);
  if (!check.valid) {
    report.message = fmt::format("no shortcut: the shortened path is not valid ({})", check.verdict);
    return result;
  }
  report.applied = true;
  report.path_length_after = candidate.cost;
  report.message = fmt::format("shortcuts: {} of {} attempts taken, path length {:.2f} m -> {:.2f} m{}", report.accepted,
                               report.attempts, report.path_length_before, report.path_length_after,
                               report.budget_exhausted ? " (time budget reached)" : "");
  result.solution = std::move(candidate);
  return result;
}

}  // namespace bboe
