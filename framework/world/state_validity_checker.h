#pragma once
// State and motion validity: a system's footprint against a world, plus the state bounds.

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

  // Integrates u from x for `steps` steps, checking the state after every step (x itself too).
  // Returns the number of valid steps taken before the first invalid one; `steps` when all are
  // valid. `end` receives the last valid state.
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
