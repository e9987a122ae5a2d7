#pragma once
// Post-smoother: optional shortcuts (shortcut.h), then time scaling along the path so that a
// robot with the model's velocity and acceleration limits can follow it from rest to rest: the
// exact time-optimal profile (time_optimal_profile.h), optionally refined for smoothness within
// a bound on the travel time (jerk_refinement.h). Anything it cannot make valid is returned
// unchanged.

#include <string>
#include <vector>

#include "framework/scenario/scenario.h"
#include "framework/smoothing/jerk_refinement.h"
#include "framework/smoothing/shortcut.h"
#include "framework/solution/solution.h"

namespace bboe {

struct SmoothingOptions {
  bool shortcut = false;
  ShortcutOptions shortcuts;
  bool refine = true;
  JerkRefinementOptions refinement;

  // Throws InputError(source, field) for values out of range.
  void check(const std::string& source) const;
};

struct SmoothingReport {
  bool smoothed = false;
  std::string message;  // one line: what was done, or why the input is returned unchanged
  std::vector<std::string> channels;                 // velocity channel names, e.g. v, w
  std::vector<double> acceleration_limit;            // per channel
  std::vector<double> peak_acceleration_before;      // per channel
  std::vector<double> peak_acceleration_after;
  double travel_time_before = 0.0;
  double travel_time_after = 0.0;     // the result's, in whole steps
  double time_optimal_travel_time = 0.0;  // the exact optimum along the (shortcut) path, full limits
  double refined_travel_time = 0.0;   // the profile the result follows, before rounding to steps
  double path_length_before = 0.0;
  double path_length_after = 0.0;
  double acceleration_margin = 0.0;  // the fraction of the limits the accepted profile was solved for
  bool refined = false;              // the accepted profile is the jerk refinement
  // Sum of squared path-acceleration changes (jerk_refinement.h) of the time-optimal profile
  // and of the refined one at the limits the repair left (0 without refinement).
  double jerk_time_optimal = 0.0;
  double jerk_refined = 0.0;
  int repairs = 0;                   // rounds of lowering limits where whole steps overshoot
  int collision_repairs = 0;         // and where the rounded path collided
  ShortcutReport shortcut;           // when options.shortcut
  // Wall times (not written to the solution): the time-optimal passes, the refinement, and the
  // whole call with validation, shortcuts excluded.
  double scaling_time_s = 0.0;
  double refinement_time_s = 0.0;
  double smoothing_time_s = 0.0;
};

struct SmoothingResult {
  Solution solution;  // the smoothed solution, or the input unchanged
  SmoothingReport report;
};

// The input must pass validateSolution; the result always does. Deterministic for the options
// (shortcuts: see ShortcutOptions::time_budget_s).
SmoothingResult smoothSolution(const Scenario& scenario, const Solution& input, const SmoothingOptions& options = {});

}  // namespace bboe
