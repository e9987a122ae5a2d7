#pragma once
// The description skeleton every system starts from (a spatial one then sets its placement).

#include <string>
#include <vector>

#include "systems/system.h"

namespace bboe {

// Dimensions from the name lists; x and y unbounded (the world bounds them), every angle
// component in [-pi, pi], every other state and control component unbounded until the caller
// sets it from the model.
SystemDescription baseDescription(std::string name, std::vector<std::string> state_names,
                                    std::vector<std::string> control_names, std::vector<int> angle_indices);

}  // namespace bboe
