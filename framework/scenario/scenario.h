#pragma once
// Scenario files: dynobench problem YAML plus extensions: polygon and circle obstacles, the
// official BBoE worlds' obstacle_buffer and boundary_buffer, and goal_tolerance.

#include <memory>
#include <string>

#include "framework/core/types.h"
#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe {

class SystemRegistry;

struct GoalRegion {
  State goal;
  double position_tolerance = 0.5;  // metres, on (x, y)
  double yaw_tolerance = -1.0;      // radians on yaw; negative: yaw is free
  // A ball in the system's own distance (System::distance, over the whole state with the
  // model's weights), as the official BBoE goals (radius 0.6 in (dx, dy, 0.25 dv) for the car):
  // used when `distance_metric` is set.
  double distance_tolerance = 0.0;
  std::shared_ptr<const System> distance_metric;

  bool contains(const State& x) const;
  // The radius around the goal's (x, y) that holds every goal state's position.
  double positionRadius() const;
  // "within 0.5 m, yaw free", "within 0.6 of the goal in the system's distance, yaw free"
  std::string describe() const;
};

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
