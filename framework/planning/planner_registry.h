#pragma once
// Planners by name. The process's registry, with the built-ins, is plannerRegistry()
// (strategies/registries.h); a program or a plug-in adds its own with add().

#include <functional>
#include <memory>
#include <string>

#include "framework/core/named_registry.h"
#include "framework/planning/planner.h"

namespace bboe {

struct PlannerEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Planner>()> make;
};

class PlannerRegistry : public NamedRegistry<PlannerEntry> {
 public:
  PlannerRegistry() : NamedRegistry("planner") {}
  // Throws InputError("--planner", name, ...) listing the known names.
  std::unique_ptr<Planner> make(const std::string& name) const { return require(name, "--planner").make(); }
};

}  // namespace bboe
