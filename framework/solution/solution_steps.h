#pragma once
// A solution as a sequence of per-step controls, and back.

#include <string>
#include <vector>

#include "framework/solution/solution.h"
#include "systems/system.h"

namespace bboe {

// A solved Solution from per-step controls: one segment per run of equal controls, every end
// and the cost re-integrated with `system` from `start` (angles wrapped).
Solution solutionFromControls(const State& start, const std::vector<Control>& controls, const System& system,
                              const std::string& scenario);
// `input` with its path replaced by these per-step controls from its own start, re-integrated:
// scenario, planner, seed, times and statistics kept.
Solution withControls(const Solution& input, const std::vector<Control>& controls, const System& system);
// Every per-step control of a solution, in order (each segment's control, duration / dt times).
std::vector<Control> stepControls(const Solution& solution, const System& system);
// The states those controls pass through from `start`, `start` first: one more than controls.
std::vector<State> stepStates(const State& start, const std::vector<Control>& controls, const System& system);

}  // namespace bboe
