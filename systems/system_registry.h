#pragma once
// Systems by name. Registration is explicit (registerBuiltinSystems, or add() from a program or a
// plug-in before it plans), never static self-registration, which a static library's linker
// silently drops.

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "systems/system.h"

namespace YAML {
class Node;
}

namespace bboe {

// Builds a system from its model YAML; throws InputError(source, key, ...) on bad values.
using SystemFactory = std::function<std::unique_ptr<System>(const YAML::Node& model, const std::string& source)>;

// Where the smoother (framework/smoothing/velocity_layout.h) finds a system's velocities: control
// components of a first-order system, or state components of a second-order one driven by
// accelerations. A system without any is refused by the smoother.
struct VelocityComponent {
  std::string name;      // "v", "w"
  int index = 0;
  bool angular = false;  // limited by max_angular_acceleration, else by max_acceleration
};
struct SmoothingLayout {
  bool in_state = false;
  std::vector<VelocityComponent> velocities;
};

struct SystemEntry {
  std::string name;
  // dynobench's names for this model ("unicycle1_v0"): the same model, integrated as
  // dynobench integrates it (explicit Euler at dt), so its problems keep their own dynamics.
  std::vector<std::string> dynobench_types;
  std::string summary;
  std::string_view default_model_yaml;  // the embedded model file
  SystemFactory factory;
  SmoothingLayout smoothing;
};

class SystemRegistry {
 public:
  // Throws std::invalid_argument for a name or dynobench type already registered.
  void add(SystemEntry entry);
  // By name or dynobench type; nullptr when unknown.
  const SystemEntry* find(const std::string& name_or_alias) const;
  const std::deque<SystemEntry>& entries() const { return entries_; }
  std::vector<std::string> names() const;

  // The system with its embedded default model, or with a model file's values on top of it;
  // asked by a dynobench type, with `integrator: euler` as well.
  // Throws InputError for an unknown name or a bad model. Defaults are built once and shared.
  std::shared_ptr<const System> makeDefault(const std::string& name_or_alias) const;
  std::shared_ptr<const System> makeFromModelFile(const std::string& name_or_alias, const std::string& model_path) const;

 private:
  const SystemEntry& require(const std::string& name_or_alias) const;

  std::deque<SystemEntry> entries_;  // a deque: references stay valid as systems are added
  mutable std::mutex defaults_mutex_;  // guards defaults_: planner threads may ask concurrently
  mutable std::map<std::string, std::shared_ptr<const System>> defaults_;
};

// Registers every built-in system (diff_drive, the unicycles, the cars, the treaded vehicle and
// the quadrotor).
void registerBuiltinSystems(SystemRegistry& registry);

// The process-wide registry with the built-ins registered (thread-safe initialisation).
SystemRegistry& systemRegistry();

}  // namespace bboe
