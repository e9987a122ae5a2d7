#pragma once
// Planners by name (edge-selection strategies and directionalities have their own lists in strategies/). Registration is explicit, from one
// registerBuiltinPlanners() (as MoveIt's registerDefaultPlanners), never from static
// initialisers, which a static library's linker silently drops.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/planning/planner.h"

namespace bboe {

struct PlannerEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Planner>()> make;
};

class PlannerRegistry {
 public:
  void add(PlannerEntry entry);
  const PlannerEntry* find(const std::string& name) const;
  // Throws InputError("--planner", name, ...) listing the known names.
  std::unique_ptr<Planner> make(const std::string& name) const;
  const std::vector<PlannerEntry>& planners() const { return planners_; }

 private:
  std::vector<PlannerEntry> planners_;
};

// Every built-in planner; both are defined in strategies/register_builtins.cc.
void registerBuiltinPlanners(PlannerRegistry& registry);
const PlannerRegistry& builtinPlanners();

}  // namespace bboe
