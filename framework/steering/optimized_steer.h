#pragma once
// Steering by a short trajectory optimisation: Ceres chooses per-step controls within the
// bounds that bring a state as close as the system's distance can to a target, obstacles
// ignored. For systems with no closed-form steer (System::exactSteer). Callers re-integrate
// and check what they use.

#include <vector>

#include "framework/core/types.h"
#include "systems/system.h"

namespace bboe {

struct OptimizedSteerOptions {
  int steps = 30;            // controls to optimise, each held for one dt
  int max_iterations = 100;  // Ceres iterations
  double max_seconds = 1e9;  // Ceres's own time limit
};

struct OptimizedSteer {
  std::vector<Control> controls;  // `steps` of them, within the bounds
  State end;                      // where they lead from `from`
  double error = 0.0;             // |distance weights .* difference(end, target)|
};

// Starts from zero controls (clamped to the bounds); a light pull of each control toward its
// neighbour keeps the optimum from chattering. Single-threaded and deterministic.
OptimizedSteer optimizeSteer(const System& system, const State& from, const State& target,
                             const OptimizedSteerOptions& options);

}  // namespace bboe
