#include "cli/planner_arguments.h"

#include <set>

#include "framework/bundle/bundle_file.h"
#include "framework/core/input_error.h"

namespace bboe {

void applyParamAssignments(Planner& planner, const std::vector<std::string>& assignments) {
  std::set<std::string> given;
  for (const std::string& assignment : assignments) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos) throw InputError("--param", assignment, "expected key=value");
    const std::string key = assignment.substr(0, eq);
    // A repeated key would silently keep its last value.
    if (!given.insert(key).second) throw InputError("--param", key, "given twice; give each parameter once");
    planner.params().set(key, assignment.substr(eq + 1));
  }
}

void useBundleFile(const std::string& path, const System& system, std::optional<EdgeBundle>& bundle, PlanningProblem& problem) {
  if (path.empty()) return;
  bundle.emplace(loadBundle(path, system));
  problem.bundle = &*bundle;
  problem.bundle_label = path;
}

}  // namespace bboe
