#pragma once
// BBoE for programs that embed it: load a scenario, load or generate a bundle, make a
// registered planner by name with its parameters, plan, validate. A plug-in adds its own
// strategies, extenders, planners and systems through strategies/registries.h (README,
// "Using BBoE from C++", names the plug-in surface).

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/bundle/bundle_file.h"
#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/default_bundle.h"
#include "framework/bundle/edge_bundle.h"
#include "framework/planning/planner.h"
#include "framework/scenario/scenario.h"
#include "framework/solution/solution.h"
#include "framework/validation/validator.h"
#include "strategies/registries.h"

namespace bboe {

// A scenario YAML read with the registered systems; InputError(path, field, ...) on bad input.
Scenario loadScenario(const std::string& path);

// The registered planners' names, in registration order.
std::vector<std::string> plannerNames();

// A registered planner with `params` (name -> value text, as `--param name=value`) set;
// InputError for an unknown planner, parameter or value out of range.
std::unique_ptr<Planner> makePlanner(const std::string& name, const std::map<std::string, std::string>& params = {});

struct PlanRequest {
  std::string planner = "bboe";
  std::map<std::string, std::string> params;
  std::uint64_t seed = 1;
  double time_limit_s = 10.0;
  std::uint64_t max_iterations = std::numeric_limits<std::uint64_t>::max();
  // nullptr: the system's default bundle (defaultBundle, cached on disk).
  const EdgeBundle* bundle = nullptr;
  std::string bundle_label = "default";
  bool sketch_trees = false;  // fill the result's tree sketches, for pictures
};

struct PlanOutcome {
  PlanResult result;            // the solution, its statistics and (when asked) tree sketches
  ValidationReport validation;  // of a solution found; "not solved within the budget" otherwise
};

// Setup, then solve under the budget; a solution found is validated (validateSolution) and the
// outcome recorded in solution.statistics["validated"]. Throws InputError for a parameter the
// scenario's system cannot take (Planner::checkParams).
PlanOutcome plan(const Scenario& scenario, const PlanRequest& request);

}  // namespace bboe
