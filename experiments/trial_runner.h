#pragma once
// One trial: plan, then validate independently; only a validated solution counts as solved.

#include <string>

#include "experiments/manifest.h"
#include "experiments/run_status.h"
#include "experiments/trial_plan.h"
#include "framework/planning/planner_statistics.h"
#include "framework/scenario/scenario.h"
#include "framework/smoothing/smoother.h"
#include "framework/solution/solution.h"

namespace bboe {

struct TrialOutcome {
  TrialSpec spec;
  RunStatus status = RunStatus::kUnknown;
  bool solved = false;  // the planner found a solution and the validator accepted it
  std::string verdict;  // the validator's line, or why there is no solution
  double wall_time_s = 0.0;
  PlannerStatistics statistics;
  Solution solution;  // kept for every planner-solved trial, valid or not
  std::optional<SmoothingReport> smoothing;  // with `smooth: true`, for every solved trial
};

TrialOutcome runTrial(const Scenario& scenario, const PlannerConfig& config, const TrialSpec& spec, const Manifest& manifest);

}  // namespace bboe
