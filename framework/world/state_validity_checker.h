#pragma once
// State and motion validity: a system's footprint against a world, plus the state bounds.
//
// Motion semantics (pinned by state_validity_checker_test): a motion is valid when the state
// after every integration step, both ends included, is valid. Nothing is checked between two
// steps, so an obstacle thinner than one step's travel can be stepped over; planners that need
// more keep dt small or inflate the footprint.

#include <span>

#include "framework/core/types.h"
#include "framework/geometry/polygon.h"
#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe {

// Per-thread scratch memory for validity checks.
struct ValidityWorkspace {
  Footprint footprint;
};

class StateValidityChecker {
 public:
  // `inflation` grows every footprint body (see System::footprint); 0 for exact states.
  StateValidityChecker(const System& system, const World& world, double inflation = 0.0)
      : system_(&system), world_(&world), inflation_(inflation) {}

  // Finite, within the system's state bounds, footprint inside the world and collision-free.
  bool isValid(const State& x, ValidityWorkspace& ws) const;

  // Integrates u from x for `steps` steps with System::step, checking x and the state after
  // every step. Returns the number of steps taken before the first invalid state (`steps` when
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

}  // namespace bboe
