#include "framework/world/state_validity_checker.h"

namespace bboe {

bool StateValidityChecker::isValid(const State& x, ValidityWorkspace& ws) const {
  if (!system_->stateInBounds(x)) return false;
  system_->footprint(x, ws.footprint, inflation_);
  return world_->isValid(ws.footprint);
}

int StateValidityChecker::propagate(const State& x, const Control& u, int steps, State& end,
                                    ValidityWorkspace& ws) const {
  end = x;
  if (!isValid(x, ws)) return 0;
  for (int k = 0; k < steps; ++k) {
    const State next = system_->step(end, u);
    if (!isValid(next, ws)) return k;
    end = next;
  }
  return steps;
}

}  // namespace bboe
