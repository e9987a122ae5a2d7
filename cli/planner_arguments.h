#pragma once
// What `bboe plan` and `bboe bench` share: a planner's `--param key=value` list.

#include <map>
#include <string>
#include <vector>

namespace bboe {

// Each "key=value" as key -> value; InputError for a malformed or repeated key (a repeat would
// silently keep its last value). The planner checks the keys and values (makePlanner).
std::map<std::string, std::string> paramAssignments(const std::vector<std::string>& assignments);

}  // namespace bboe
