#pragma once
// dynobench's trajectory files (states and actions at the model's dt, as iDb-A* writes its
// solutions) to and from bboe-solution/1.

#include <string>

#include "framework/solution/solution.h"
#include "framework/solution/solution_steps.h"
#include "systems/system.h"

namespace bboe {

struct DynobenchTrajectory {
  std::vector<State> states;     // one more than actions
  std::vector<Control> actions;  // each held for one dt
};

// Reads `states` and `actions` at the top level or under `result` (a map, or a list whose
// first entry is used), as dynobench's Trajectory::read_from_yaml accepts. Throws InputError
// naming the file and the field on anything malformed.
DynobenchTrajectory loadDynobenchTrajectory(const std::string& path, const System& system);

// A solution from a dynobench trajectory's first state and actions (solutionFromControls): the
// file's own states are not trusted, as the validator trusts none.
Solution solutionFromDynobench(const DynobenchTrajectory& trajectory, const System& system, const std::string& scenario);
// A solution as dynobench writes one: states at every dt, actions, and its cost, the
// trajectory's duration in seconds.
std::string dynobenchTrajectoryYaml(const Solution& solution, const System& system);

}  // namespace bboe
