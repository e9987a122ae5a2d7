#include "cli/planner_arguments.h"

#include "framework/core/input_error.h"

namespace bboe {

std::map<std::string, std::string> paramAssignments(const std::vector<std::string>& assignments) {
  std::map<std::string, std::string> params;
  for (const std::string& assignment : assignments) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos) throw InputError("--param", assignment, "expected key=value");
    const std::string key = assignment.substr(0, eq);
    if (!params.emplace(key, assignment.substr(eq + 1)).second) {
      throw InputError("--param", key, "given twice; give each parameter once");
    }
  }
  return params;
}

}  // namespace bboe
