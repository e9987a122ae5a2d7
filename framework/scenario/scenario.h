#pragma once
// Scenario files: dynobench problem YAML plus extensions: polygon and circle obstacles, the
// official BBoE worlds' obstacle_buffer and boundary_buffer, and goal_tolerance.

#include <memory>
#include <string>

#include "framework/core/types.h"
#include "framework/scenario/goal_region.h"
#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe {

class SystemRegistry;

struct Scenario {
  std::string name;
  std::string path;  // the file it came from ("" for generated ones)
  std::shared_ptr<const System> system;
  World world;
  State start;
  GoalRegion goal;
};

// Parses and checks a scenario. Every problem (a missing key, a wrong length, NaN, a negative
// size, a non-simple polygon, an unknown system, a start or goal out of bounds or in
// collision) throws InputError naming the file and the field.
Scenario loadScenario(const std::string& path, const SystemRegistry& systems);
Scenario parseScenario(const std::string& yaml_text, const std::string& source_name, const SystemRegistry& systems);

// Writes a scenario back as YAML (dynobench keys plus our extensions).
std::string scenarioToYaml(const Scenario& scenario);

}  // namespace bboe
