#include "strategies/checked_motion.h"

namespace bboe {

std::optional<Expansion> integrateChecked(const StateValidityChecker& checker, ValidityWorkspace& ws, const State& x,
                                          const Control& u, int steps, double h, PlannerStatistics& stats) {
  ++stats.propagation_attempts;
  Expansion motion{x, u, steps, 0.0};
  for (int s = 0; s < steps; ++s) {
    State next;
    {
      PhaseTimer t(stats.phases.propagation_s);
      next = checker.system().stepBy(motion.new_state, u, h);
      motion.length += System::positionDistance(motion.new_state, next);
    }
    PhaseTimer t(stats.phases.collision_s);
    ++stats.collision_checks;
    if (!checker.isValid(next, ws)) return std::nullopt;
    motion.new_state = next;
  }
  return motion;
}

}  // namespace bboe
