#pragma once
// Time-scaling post-smoother: retimes any valid solution along its own geometric path so that
// a robot with the model's velocity and acceleration limits can follow it, from rest to rest,
// in the least travel time the solver finds. Anything it cannot make valid is returned unchanged.

#include <string>
#include <vector>

#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"

namespace bboe {

struct SmoothingReport {
  bool smoothed = false;
  std::string message;  // one line: what was done, or why the input is returned unchanged
  std::vector<std::string> channels;                 // velocity channel names, e.g. v, w
  std::vector<double> acceleration_limit;            // per channel
  std::vector<double> peak_acceleration_before;      // per channel
  std::vector<double> peak_acceleration_after;
  double travel_time_before = 0.0;
  double travel_time_after = 0.0;
  double path_length_before = 0.0;
  double path_length_after = 0.0;
  double acceleration_margin = 0.0;  // the fraction of the limits the accepted profile was solved for
  double solve_time_s = 0.0;         // Ceres time, summed over attempts (not written to the solution)
};

struct SmoothingResult {
  Solution solution;  // the smoothed solution, or the input unchanged
  SmoothingReport report;
};

// The input must pass validateSolution; the result always does. Deterministic.
SmoothingResult smoothSolution(const Scenario& scenario, const Solution& input);

}  // namespace bboe
