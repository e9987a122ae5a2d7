#pragma once
// The input solution unrolled into its integration steps: the path the smoother retimes, and
// the speed problem along it.

#include <vector>

#include "framework/smoothing/speed_profile.h"
#include "framework/smoothing/velocity_layout.h"
#include "framework/solution/solution.h"
#include "systems/system.h"

namespace bboe {

struct InputPath {
  double dt = 0.1;
  std::vector<Control> controls;  // one per step
  std::vector<State> states;      // before the first step and after every step
};

InputPath unrollSolution(const System& system, const Solution& solution);

// One node per step boundary, tau = the input's time there.
SpeedProblem speedProblemFor(const InputPath& path, const VelocityLayout& layout);

}  // namespace bboe
