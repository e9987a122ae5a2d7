#pragma once
// The independent solution validator. It re-integrates every segment with System::step and
// re-checks every step against the World; it shares no code with any planner.

#include <string>

#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"

namespace bboe {

struct ValidationReport {
  bool valid = false;
  std::string verdict;        // one line: "valid: 12 segments, 341 steps, cost 17.30" or the first failure
  int failed_segment = -1;    // index of the first failing segment, -1 when none
  double recomputed_cost = 0.0;
  int steps = 0;
};

inline constexpr double kEndStateTolerance = 1e-6;

ValidationReport validateSolution(const Scenario& scenario, const Solution& solution);

}  // namespace bboe
