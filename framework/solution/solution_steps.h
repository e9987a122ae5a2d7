#pragma once
// A solution as a sequence of per-step controls, and back.

#include <array>
#include <string>
#include <vector>

#include "framework/solution/solution.h"
#include "systems/system.h"

namespace bboe {

// A solved Solution from per-step controls: one segment per run of equal controls, every end
// and the cost re-integrated with `system` from `start` (angles wrapped).
Solution solutionFromControls(const State& start, const std::vector<Control>& controls, const System& system,
                              const std::string& scenario);
// The statistics keys that describe a solution's path rather than the planner's run: a derived
// path drops them ("validated" from a sweep's check, "smoothing" from a smoother's report).
inline constexpr std::array<const char*, 2> kPathStatistics = {"validated", "smoothing"};
// `input` with its path replaced by these per-step controls from its own start, re-integrated:
// scenario, planner, seed, times and the planner's statistics kept; the cost recomputed, the
// recorded travel time and kPathStatistics dropped.
Solution withControls(const Solution& input, const std::vector<Control>& controls, const System& system);
// Every per-step control of a solution, in order (each segment's control, duration / dt times).
std::vector<Control> stepControls(const Solution& solution, const System& system);
// The states those controls pass through from `start`, `start` first: one more than controls.
std::vector<State> stepStates(const State& start, const std::vector<Control>& controls, const System& system);

}  // namespace bboe
