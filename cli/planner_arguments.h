#pragma once
// The options `bboe plan` and `bboe bench` share: a planner's `--param key=value` list and an
// optional `--bundle` file.

#include <optional>
#include <string>
#include <vector>

#include "framework/bundle/edge_bundle.h"
#include "framework/planning/planner.h"

namespace bboe {

// Applies each "key=value" to the planner's declared parameters (InputError otherwise).
void applyParamAssignments(Planner& planner, const std::vector<std::string>& assignments);

// Loads `path` for the scenario's system into `bundle` and points the problem at it; an empty
// path keeps the system's default bundle.
void useBundleFile(const std::string& path, const System& system, std::optional<EdgeBundle>& bundle, PlanningProblem& problem);

}  // namespace bboe
