#include "framework/world/state_validity_checker.h"

#include <cmath>
#include <utility>

namespace bboe {

bool StateValidityChecker::isValid(const State& x, ValidityWorkspace& ws) const {
  if (!system_->stateInBounds(x)) return false;
  system_->footprint(x, ws.footprint, inflation_);
  return world_->isValid(ws.footprint);
}

bool StateValidityChecker::isValidStep(const State& from, const Control& u, const State& to,
                                       ValidityWorkspace& ws) const {
  return SweptMotion(*this, from, u, system_->dt(), ws).stepTo(to);
}

int StateValidityChecker::propagate(const State& x, const Control& u, int steps, State& end,
                                    ValidityWorkspace& ws) const {
  end = x;
  if (!isValid(x, ws)) return 0;
  SweptMotion motion(*this, x, u, steps * system_->dt(), ws);
  for (int k = 0; k < steps; ++k) {
    State next = system_->step(end, u);
    if (!motion.stepTo(next)) return k;
    end = std::move(next);
  }
  return steps;
}

SweptMotion::SweptMotion(const StateValidityChecker& checker, const State& start, const Control& u, double duration,
                         ValidityWorkspace& ws)
    : checker_(checker),
      ws_(ws),
      growth_(checker.inflation() + checker.system().sweepDeviation(start, u, duration)) {
  checker.system().footprint(start, ws_.previous.footprint, growth_);
  // NaN growth (a NaN control or state) must refuse every step, not grow nothing.
  usable_ = growth_ >= 0.0 && checker.world().boundSweepEnd(ws_.previous);
}

bool SweptMotion::stepTo(const State& next) {
  const System& system = checker_.system();
  if (!usable_ || !system.stateInBounds(next)) return false;
  system.footprint(next, ws_.next.footprint, growth_);
  const World& world = checker_.world();
  if (!world.boundSweepEnd(ws_.next) || !world.isValidSweep(ws_.previous, ws_.next)) return false;
  std::swap(ws_.previous, ws_.next);
  return true;
}

}  // namespace bboe
