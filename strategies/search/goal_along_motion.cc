#include "strategies/search/goal_along_motion.h"

namespace bboe {

void declareGoalStepsWithin(ParamSet& params, double* within) {
  params.declare("goal_steps_within", within, 0.0, 1e6,
                 "a forward motion ending this close to the goal (its ball's distance, else System::distance) is "
                 "tested step by step and cut at its first step in the goal (the official code: 3.0); 0: ends only");
}

bool reachesGoalAlong(const System& system, const GoalRegion& goal, double within, const State& from, Expansion& motion) {
  if (goal.contains(motion.new_state)) return true;
  if (!(within > 0.0)) return false;
  const double to_goal = goal.ball ? goal.ball->distance(motion.new_state, goal.goal) : system.distance(motion.new_state, goal.goal);
  if (!(to_goal < within)) return false;
  State x = from;
  double length = 0.0;
  for (int s = 1; s < motion.steps; ++s) {
    const State next = system.step(x, motion.control);
    length += system.positionDistance(x, next);
    x = next;
    if (goal.contains(x)) {
      motion = Expansion{x, motion.control, s, length};
      return true;
    }
  }
  return false;
}

}  // namespace bboe
