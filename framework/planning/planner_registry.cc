#include "framework/planning/planner_registry.h"

#include "framework/core/input_error.h"

namespace bboe {

void PlannerRegistry::add(PlannerEntry entry) { planners_.push_back(std::move(entry)); }

const PlannerEntry* PlannerRegistry::find(const std::string& name) const {
  for (const PlannerEntry& e : planners_)
    if (e.name == name) return &e;
  return nullptr;
}

std::unique_ptr<Planner> PlannerRegistry::make(const std::string& name) const {
  if (const PlannerEntry* e = find(name)) return e->make();
  std::string known;
  for (const PlannerEntry& e : planners_) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError("--planner", name, "unknown planner (known: " + known + ")");
}

}  // namespace bboe
