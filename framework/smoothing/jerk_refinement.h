#pragma once
// A smoother speed profile than the time-optimal one, which is bang-bang: its path acceleration
// jumps between the limits. Ceres minimises the squared changes of the path acceleration
// (a discrete jerk) over knots every few nodes (x linear in tau between them), each knot's
// squared speed kept between the time-optimal one and that one slowed by
// (1 + max_time_increase)^2. The time-optimal passes then cap the result under every limit,
// and it is kept only if its travel time stays within (1 + max_time_increase) of the optimum.

#include <vector>

#include "framework/smoothing/speed_profile.h"

namespace bboe {

struct JerkRefinementOptions {
  double max_time_increase = 0.05;  // fraction of the time-optimal travel time
  int max_iterations = 5;           // Ceres iterations; fixed, so results do not depend on speed
};

struct RefinedProfile {
  SpeedProfile profile;       // feasible under every limit (scaled by the problem's limit_scale)
  bool improved = false;      // false: the time-optimal profile is kept (refinement did not help)
  double jerk_before = 0.0;   // sum of squared path-acceleration changes, time-optimal
  double jerk_after = 0.0;    // and refined
  double solve_time_s = 0.0;  // Ceres and the capping passes
};

RefinedProfile refineProfile(const SpeedProblem& problem, const SpeedProfile& time_optimal,
                             const JerkRefinementOptions& options);

// The sum of squared changes of the path acceleration between consecutive intervals.
double profileJerk(const SpeedProblem& problem, const std::vector<double>& squared_speed);

}  // namespace bboe
