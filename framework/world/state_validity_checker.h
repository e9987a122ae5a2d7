#pragma once
// State and motion validity: a system's footprint against a world, plus the state bounds.
//
// Motion semantics (pinned by state_validity_checker_test): a motion is valid when every state
// after an integration step is within the state bounds, and the footprint swept between every
// two consecutive states is collision-free. The sweep is bounded conservatively: the convex
// hull of the two ends' bodies, each grown by the system's sweepDeviation, tested exactly.

#include <span>

#include "framework/core/types.h"
#include "framework/geometry/polygon.h"
#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe {

// Per-thread scratch memory for validity checks.
struct ValidityWorkspace {
  Footprint footprint;
  World::SweepEnd previous;  // a SweptMotion's last state
  World::SweepEnd next;
};

class StateValidityChecker {
 public:
  // `inflation` grows every footprint body (see System::footprint); 0 for exact states.
  StateValidityChecker(const System& system, const World& world, double inflation = 0.0)
      : system_(&system), world_(&world), inflation_(inflation) {}

  // Finite, within the system's state bounds, footprint inside the world and collision-free.
  bool isValid(const State& x, ValidityWorkspace& ws) const;

  // One integration step under u from `from` (earlier in time) to `to`: `to` within the state
  // bounds and the swept footprint collision-free. `from` is not bounds-checked.
  bool isValidStep(const State& from, const Control& u, const State& to, ValidityWorkspace& ws) const;

  // Integrates u from x for `steps` steps with System::step, checking x and the sweep into
  // every step. Returns the number of steps taken before the first invalid one (`steps` when
  // all are valid) and sets `end` to the last valid state. When x itself is invalid it returns
  // 0 with end = x; callers that must tell this from "the first step fails" check isValid(x).
  int propagate(const State& x, const Control& u, int steps, State& end, ValidityWorkspace& ws) const;

  const System& system() const { return *system_; }
  const World& world() const { return *world_; }
  double inflation() const { return inflation_; }

 private:
  const System* system_;
  const World* world_;
  double inflation_;
};

// A constant-control motion checked step by step as it is integrated (either way in time): each
// new state against the state bounds, and the sweep from the previous state to it. Every body
// is grown by the checker's inflation plus the system's sweepDeviation over the whole motion,
// so each state's footprint is placed once.
class SweptMotion {
 public:
  // `duration`: the whole motion's signed length in seconds from `start` (negative when it is
  // integrated backward, start being its end in time). `start` itself is not checked.
  SweptMotion(const StateValidityChecker& checker, const State& start, const Control& u, double duration,
              ValidityWorkspace& ws);

  // True when `next` is within the state bounds and the sweep from the previous state is
  // collision-free; `next` is then the previous state. After a false the motion is over.
  bool stepTo(const State& next);

 private:
  const StateValidityChecker& checker_;
  ValidityWorkspace& ws_;
  double growth_;
  bool usable_;  // a finite growth and a start inside the bounds
};

}  // namespace bboe
