#include "framework/solution/solution_steps.h"

#include <utility>

#include <cmath>

namespace bboe {

Solution solutionFromControls(const State& start, const std::vector<Control>& controls, const System& system,
                              const std::string& scenario) {
  Solution s;
  s.scenario = scenario;
  s.system = system.name();
  s.solved = true;
  s.dt = system.dt();
  s.start = system.wrapped(start);
  State x = s.start;
  for (const Control& u : controls) {
    State next = system.step(x, u);
    s.cost += system.positionDistance(x, next);
    x = std::move(next);
    if (!s.segments.empty() && s.segments.back().control == u) {
      s.segments.back().duration += system.dt();
      s.segments.back().end = x;
    } else {
      s.segments.push_back({u, system.dt(), x});
    }
  }
  // Durations summed step by step drift in their last bits; the format wants whole steps.
  for (Segment& segment : s.segments) segment.duration = std::round(segment.duration / system.dt()) * system.dt();
  return s;
}

Solution withControls(const Solution& input, const std::vector<Control>& controls, const System& system) {
  Solution out = input;
  Solution path = solutionFromControls(input.start, controls, system, input.scenario);
  out.segments = std::move(path.segments);
  out.cost = path.cost;
  out.cost_recorded = true;
  // The input's file may have recorded its own travel time; the new path has not recorded one.
  out.recorded_travel_time_s.reset();
  // Verdicts about the input's path do not hold for this one; the planner's run still does.
  for (const char* key : kPathStatistics) out.statistics.erase(key);
  return out;
}

std::vector<Control> stepControls(const Solution& solution, const System& system) {
  std::vector<Control> controls;
  for (const Segment& segment : solution.segments) {
    const long steps = std::lround(segment.duration / system.dt());
    for (long k = 0; k < steps; ++k) controls.push_back(segment.control);
  }
  return controls;
}

std::vector<State> stepStates(const State& start, const std::vector<Control>& controls, const System& system) {
  std::vector<State> states{start};
  states.reserve(controls.size() + 1);
  for (const Control& u : controls) states.push_back(system.step(states.back(), u));
  return states;
}

}  // namespace bboe
