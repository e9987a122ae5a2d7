#pragma once
// Whole-trajectory optimisation by multiple shooting (Ceres): from a motion that reaches the goal,
// find a shorter one in travel time, with the system's own integrator, its control and state
// bounds, and the exact goal. Obstacles are not modelled here: callers validate what they use,
// and keep their input when the result collides.
//
// Two solves. The first frees the step length (one time scale s in [min_time_scale, 1] for all
// steps) and minimises the travel time K s dt plus a light pull between neighbouring controls,
// the dynamics and the goal as heavily weighted defects. The result is re-discretised to whole
// steps of the system's dt (dynobench's fixed-dt models need exactly that), ceil(K s) steps, and
// solved again at that fixed dt; if the rolled-out controls miss the goal, one step more is
// tried, up to the input's length.

#include <string>
#include <vector>

#include "framework/core/types.h"
#include "systems/system.h"

namespace bboe {

struct TrajectoryOptimizerOptions {
  double min_time_scale = 0.2;      // the free-time solve may shrink every step to this share of dt
  double dynamics_weight = 1e3;     // weight of each step's defect (state units)
  double smoothness_weight = 1e-2;  // pull between neighbouring controls
  double time_weight = 1.0;         // weight of the travel time (s)
  double goal_tolerance = 1e-3;     // System::distance from the rolled-out end to the goal
  int max_iterations = 100;         // Ceres iterations per solve
  int max_extra_steps = 3;          // re-discretisations tried after ceil(K s)
  void check(const std::string& source) const;  // throws InputError naming the field
};

struct OptimizedTrajectory {
  std::vector<Control> controls;  // one per dt step; the input's when not improved
  bool improved = false;          // fewer steps than the input, and the goal within tolerance
  double goal_error = 0.0;        // System::distance(rolled-out end, goal) of `controls`
  int solves = 0;                 // Ceres solves run
  std::string why;                // when not improved
};

// `controls` lead from `start` (one per dt step, within the bounds) to `goal` within
// options.goal_tolerance, or close enough for the solves to close the gap. Single-threaded and
// deterministic.
OptimizedTrajectory optimizeTrajectory(const System& system, const State& start, const State& goal,
                                       const std::vector<Control>& controls, const TrajectoryOptimizerOptions& options);

}  // namespace bboe
