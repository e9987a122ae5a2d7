#pragma once
// The planner facade: a named planner with declared parameters solves a problem until a
// termination condition. The result is a solution in the "bboe-solution/1" form plus statistics.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "framework/geometry/polygon.h"
#include "framework/planning/param_set.h"
#include "framework/planning/planner_statistics.h"
#include "framework/planning/termination.h"
#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"

namespace bboe {

class EdgeBundle;

struct PlanningProblem {
  const Scenario* scenario = nullptr;
  // The bundle for bundle-based planners; nullptr means the system's embedded default bundle.
  const EdgeBundle* bundle = nullptr;
  std::string bundle_label = "default";  // recorded with the results
  std::uint64_t seed = 1;
  // Fill PlanResult's tree sketches (for pictures, `bboe plan --svg`): off, they cost nothing.
  bool sketch_trees = false;
};

// A tree's (x, y) skeleton, for pictures.
struct TreeSketch {
  std::vector<Point2> nodes;
  std::vector<int> parents;  // -1 for the root
};

struct PlanResult {
  Solution solution;  // solved == false when the budget ran out
  PlannerStatistics statistics;
  TreeSketch forward_tree;
  TreeSketch reverse_tree;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  ParamSet& params() { return params_; }
  const ParamSet& params() const { return params_; }

  // Work that reads nothing but the problem's bundle and system (loading or generating the
  // bundle, building its indexes), done before the clock starts. solve() does it itself when
  // it was not done, inside the clock.
  virtual void setup(const PlanningProblem&) {}
  // Throws InputError(source, name) for a parameter the user set that does nothing for this
  // system (whether it matters can depend on the system: theta has no components to bound on
  // diff_drive). setupAndSolve calls it; sweeps call it for every scenario before any trial.
  virtual void checkParams(const System& /*system*/) const {}
  virtual PlanResult solve(const PlanningProblem& problem, const Termination& termination) = 0;

 protected:
  ParamSet params_;
};

// How every caller runs a planner: setup (timed, into solution.setup_time_s), then solve
// under a budget that starts after setup.
PlanResult setupAndSolve(Planner& planner, const PlanningProblem& problem, double time_limit_s,
                         std::uint64_t max_iterations = std::numeric_limits<std::uint64_t>::max());

}  // namespace bboe
