// The validator re-checks states and sweeps with System and World directly, not through
// StateValidityChecker: the planners use that class, and a bug in it must not be able to
// hide itself by being run twice. (System::sweepDeviation and World::isValidSweep are shared
// with the planners, as System::step and World::isValid are; the independent re-check of the
// motion between steps is experiments/certification/substep_recheck.py.)
#include "framework/validation/validator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace bboe {

namespace {

// Durations are whole dt steps up to float rounding of their decimal representation.
constexpr double kStepRelativeTolerance = 1e-9;
constexpr double kStartTolerance = 1e-6;
constexpr double kCostRelativeTolerance = 1e-6;
// Controls are read back from text: a bound written with 6 significant digits (dynobench's
// 1.0472 for the model's 1.047198) is off by at most half a unit in its sixth digit, 5e-6 of it.
constexpr double kControlBoundRelativeTolerance = 5e-6;
// Guards the step-count conversion and keeps a corrupt duration from running for hours.
constexpr double kMaxSegmentSteps = 1e7;

template <typename Vector>
std::string formatVector(const Vector& v) {
  return fmt::format("({:.6g})", fmt::join(v.begin(), v.end(), ", "));
}

// The largest componentwise difference, angle components compared as shortest rotations.
double stateDifference(const System& system, const State& a, const State& b) {
  return system.difference(a, b).cwiseAbs().maxCoeff();
}

bool controlWithinBounds(const ControlBounds& bounds, const Control& u) {
  if (!u.allFinite()) return false;
  const Control slack = kControlBoundRelativeTolerance * bounds.lower.cwiseAbs().cwiseMax(bounds.upper.cwiseAbs());
  return ((u.array() >= bounds.lower.array() - slack.array()) && (u.array() <= bounds.upper.array() + slack.array())).all();
}

struct Failure {
  int segment = -1;  // -1 for failures of the whole solution
  int step = -1;     // -1 for failures of a whole segment
  std::string message;
};

class SolutionChecker {
 public:
  SolutionChecker(const Scenario& scenario, const Solution& solution)
      : scenario_(scenario), solution_(solution), system_(*scenario.system), world_(scenario.world) {}

  std::optional<Failure> run() {
    if (!solution_.solved) return Failure{-1, -1, "not solved"};
    if (auto f = checkHeader()) return f;
    for (std::size_t i = 0; i < solution_.segments.size(); ++i) {
      if (auto f = checkSegmentShape(static_cast<int>(i))) return f;
    }
    if (auto f = checkState(solution_.start, 0, 0)) return f;
    for (std::size_t i = 0; i < solution_.segments.size(); ++i) {
      if (auto f = reintegrateSegment(static_cast<int>(i))) return f;
    }
    if (auto f = checkGoal()) return f;
    if (auto f = checkCost()) return f;
    return checkTravelTime();
  }

  double recomputedCost() const { return cost_; }
  int steps() const { return steps_; }

 private:
  std::optional<Failure> checkHeader() const {
    if (solution_.system != system_.name()) {
      return Failure{-1, -1, fmt::format("system '{}' does not match the scenario's '{}'", solution_.system, system_.name())};
    }
    if (solution_.start.size() != system_.stateDim()) {
      return Failure{-1, -1, fmt::format("start has {} components, {} has {}", solution_.start.size(), system_.name(),
                                     system_.stateDim())};
    }
    if (stateDifference(system_, solution_.start, scenario_.start) > kStartTolerance) {
      return Failure{-1, -1, fmt::format("start {} differs from the scenario start {}", formatVector(solution_.start),
                                     formatVector(scenario_.start))};
    }
    if (std::abs(solution_.dt - system_.dt()) > kStepRelativeTolerance * system_.dt()) {
      return Failure{-1, -1, fmt::format("dt {} differs from the system's {}", solution_.dt, system_.dt())};
    }
    return std::nullopt;
  }

  std::optional<Failure> checkSegmentShape(int index) const {
    const Segment& s = solution_.segments[static_cast<std::size_t>(index)];
    if (!stepCount(s.duration)) {
      return Failure{index, -1, fmt::format("duration {} is not a positive whole number of dt steps ({})", s.duration,
                                        system_.dt())};
    }
    if (s.control.size() != system_.controlDim()) {
      return Failure{index, -1, fmt::format("control has {} components, {} has {}", s.control.size(), system_.name(),
                                        system_.controlDim())};
    }
    if (!controlWithinBounds(system_.controlBounds(), s.control)) {
      const ControlBounds& b = system_.controlBounds();
      return Failure{index, -1, fmt::format("control {} outside the bounds [{}, {}] (relative tolerance {:g})",
                                        formatVector(s.control), formatVector(b.lower), formatVector(b.upper),
                                        kControlBoundRelativeTolerance)};
    }
    if (s.end.size() != system_.stateDim()) {
      return Failure{index, -1, fmt::format("end has {} components, {} has {}", s.end.size(), system_.name(),
                                        system_.stateDim())};
    }
    return std::nullopt;
  }

  std::optional<int> stepCount(double duration) const {
    const double steps = duration / system_.dt();
    if (!(steps >= 0.5 && steps <= kMaxSegmentSteps)) return std::nullopt;
    const double whole = std::round(steps);
    if (std::abs(whole * system_.dt() - duration) > kStepRelativeTolerance * duration) return std::nullopt;
    return static_cast<int>(whole);
  }

  // Step 0 is the state the segment starts from, step k the state after k integration steps.
  std::optional<Failure> checkState(const State& recorded, int segment, int step) {
    const State x = system_.wrapped(recorded);  // a recorded yaw of -3.1477 is the state at 3.1355
    if (!system_.stateInBounds(x)) {
      return Failure{segment, step, fmt::format("state {} out of the state bounds", formatVector(x))};
    }
    system_.footprint(x, footprint_);
    if (!world_.isValid(footprint_)) {
      return Failure{segment, step, fmt::format("collision (obstacle or world boundary) at {}", formatVector(x))};
    }
    return std::nullopt;
  }

  // Integrates from the previous recorded end, so one bad segment is reported as itself and
  // does not shift every segment after it. Every step's state is checked, then the footprint
  // swept from the state before it: the convex hull of the two, grown by the system's bound on
  // how far the motion strays from straight lines between them.
  std::optional<Failure> reintegrateSegment(int index) {
    const Segment& s = solution_.segments[static_cast<std::size_t>(index)];
    State x = index == 0 ? solution_.start : solution_.segments[static_cast<std::size_t>(index) - 1].end;
    if (index > 0) {
      if (auto f = checkState(x, index, 0)) return f;
    }
    const int steps = *stepCount(s.duration);
    for (int k = 1; k <= steps; ++k) {
      State next = system_.step(x, s.control);
      cost_ += system_.positionDistance(x, next);
      ++steps_;
      if (auto f = checkState(next, index, k)) return f;
      // Each step's own bound, the least a planner may have grown it by: the planners bound a
      // whole motion at once, which is never less.
      const double growth = system_.sweepDeviation(x, s.control, system_.dt());
      system_.footprint(x, swept_from_.footprint, growth);
      system_.footprint(next, swept_to_.footprint, growth);
      if (!(growth >= 0.0) || !world_.boundSweepEnd(swept_from_) || !world_.boundSweepEnd(swept_to_) ||
          !world_.isValidSweep(swept_from_, swept_to_)) {
        return Failure{index, k, fmt::format("collision between steps {} and {} ({} to {}, swept footprint grown by {:.3g})",
                                             k - 1, k, formatVector(x), formatVector(next), growth)};
      }
      x = std::move(next);
    }
    const double gap = stateDifference(system_, s.end, x);
    if (!(gap <= kEndStateTolerance)) {
      return Failure{index, -1, fmt::format("recorded end {} differs from the re-integrated {} by {:.3g} (tolerance {:g})",
                                        formatVector(s.end), formatVector(x), gap, kEndStateTolerance)};
    }
    return std::nullopt;
  }

  std::optional<Failure> checkGoal() const {
    const bool empty = solution_.segments.empty();
    const State& last = empty ? solution_.start : solution_.segments.back().end;
    if (scenario_.goal.contains(system_.wrapped(last))) return std::nullopt;
    return Failure{static_cast<int>(solution_.segments.size()) - 1, -1,
                   fmt::format("end {} is not in the goal region around {} ({})", formatVector(last),
                               formatVector(scenario_.goal.goal), scenario_.goal.describe())};
  }

  std::optional<Failure> checkCost() const {
    if (!solution_.cost_recorded) return std::nullopt;
    if (std::abs(solution_.cost - cost_) <= kCostRelativeTolerance * cost_ + 1e-12) return std::nullopt;
    return Failure{-1, -1, fmt::format("recorded cost {} differs from the recomputed {}", solution_.cost, cost_)};
  }

  // Steps times dt, counted by the checker as it re-integrates.
  std::optional<Failure> checkTravelTime() const {
    if (!solution_.recorded_travel_time_s) return std::nullopt;
    const double recomputed = steps_ * solution_.dt;
    const double recorded = *solution_.recorded_travel_time_s;
    if (std::abs(recorded - recomputed) <= kCostRelativeTolerance * recomputed + 1e-12) return std::nullopt;
    return Failure{-1, -1, fmt::format("recorded travel time {} s differs from the {} steps' {} s", recorded, steps_, recomputed)};
  }

  const Scenario& scenario_;
  const Solution& solution_;
  const System& system_;
  const World& world_;
  Footprint footprint_;
  World::SweepEnd swept_from_;
  World::SweepEnd swept_to_;
  double cost_ = 0.0;
  int steps_ = 0;
};

}  // namespace

ValidationReport validateSolution(const Scenario& scenario, const Solution& solution) {
  SolutionChecker checker(scenario, solution);
  const std::optional<Failure> failure = checker.run();
  ValidationReport report;
  report.recomputed_cost = checker.recomputedCost();
  report.steps = checker.steps();
  if (!failure) {
    report.valid = true;
    report.verdict = fmt::format("valid: {} segments, {} steps, cost {:.2f}, swept between steps",
                                 solution.segments.size(), report.steps, report.recomputed_cost);
    return report;
  }
  report.failed_segment = failure->segment;
  report.failed_step = failure->step;
  std::string where;
  if (failure->segment >= 0) where += fmt::format("segment {}", failure->segment);
  if (failure->step >= 0) where += fmt::format(" step {}", failure->step);
  report.verdict = where.empty() ? fmt::format("invalid: {}", failure->message)
                                 : fmt::format("invalid: {}: {}", where, failure->message);
  return report;
}

}  // namespace bboe
