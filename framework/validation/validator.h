#pragma once
// The solution validator. It re-integrates every segment with System::step and re-checks every
// step and the footprint swept between steps against the World, sharing no code with the
// planners beyond the model (System) and the world's exact tests (World).

#include <string>

#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"

namespace bboe {

struct ValidationReport {
  bool valid = false;
  std::string verdict;        // one line: "valid: 12 segments, 341 steps, cost 17.30, swept between steps" or the first failure
  int failed_segment = -1;    // index of the first failing segment, -1 when none
  int failed_step = -1;       // within failed_segment: 0 its first state, k after k steps; -1 when none
  double recomputed_cost = 0.0;
  int steps = 0;
};

inline constexpr double kEndStateTolerance = 1e-6;

// Checks, first failure wins: solved; system name; start (1e-6) and dt against the scenario's
// system; every segment's duration (a positive whole number of dt steps), control dimension
// and bounds (5e-6 relative, so a bound written with 6 significant digits passes); then
// re-integrates each segment from the previous recorded end, checking state bounds (angles
// taken modulo 2 pi) and collision at every step, the footprint swept between every two steps
// (the convex hull of both ends' bodies grown by System::sweepDeviation, reported as "collision
// between steps k-1 and k" at step k), and the recorded end (kEndStateTolerance,
// angles wrapped); the last end in the goal region (GoalRegion::contains, the planners' own
// test); the recorded cost against the recomputed (x, y) path length (1e-6 relative); a recorded travel
// time against the steps times dt (1e-6 relative).
ValidationReport validateSolution(const Scenario& scenario, const Solution& solution);

}  // namespace bboe
