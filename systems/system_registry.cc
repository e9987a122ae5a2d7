#include "systems/system_registry.h"

#include "framework/core/yaml_errors.h"

#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "framework/core/input_error.h"
#include "systems/car_with_trailer.h"
#include "systems/diff_drive.h"
#include "systems/official_car_with_trailer.h"
#include "systems/quadrotor_6d.h"
#include "systems/treaded_vehicle.h"
#include "systems/unicycle.h"

namespace bboe {

namespace {

std::string embeddedSource(const SystemEntry& entry) { return "<embedded>/systems/models/" + entry.name + ".yaml"; }

// A dynobench type names its model integrated as dynobench does, under the type's own name
// (so solutions, bundles and exports say which of the two they belong to).
// dynobench's problems are defined by its Euler integration, so the type overrides the key.
YAML::Node asAskedFor(YAML::Node model, const SystemEntry& entry, const std::string& name_or_type) {
  if (name_or_type == entry.name) return model;
  model["integrator"] = "euler";
  model["dynobench_type"] = name_or_type;
  return model;
}

// The embedded defaults with every key of the user's file on top. Keys the defaults lack are
// refused, so a typo does not silently leave a default in place.
YAML::Node loadModelOverDefaults(const SystemEntry& entry, const std::string& model_path) {
  YAML::Node overrides;
  try {
    overrides = YAML::LoadFile(model_path);
  } catch (const YAML::Exception& e) {
    throw InputError(model_path, "", fmt::format("cannot read model: {}", e.what()));
  }
  if (!overrides.IsMap()) throw InputError(model_path, "", "a model must be a YAML map of key: value");
  YAML::Node merged = YAML::Load(std::string(entry.default_model_yaml));
  for (const auto& item : overrides) {
    const std::string key = item.first.as<std::string>();
    if (!merged[key]) throw InputError(model_path, key, fmt::format("unknown key for system {}", entry.name));
    merged[key] = item.second;
  }
  return merged;
}

}  // namespace

void SystemRegistry::add(SystemEntry entry) {
  if (entry.name.empty()) throw std::invalid_argument("a system needs a name");
  if (find(entry.name) != nullptr) throw std::invalid_argument("system registered twice: " + entry.name);
  for (const std::string& type : entry.dynobench_types)
    if (find(type) != nullptr) throw std::invalid_argument("dynobench type registered twice: " + type);
  entries_.push_back(std::move(entry));
}

std::vector<std::string> SystemRegistry::names() const {
  std::vector<std::string> out;
  for (const SystemEntry& entry : entries_) out.push_back(entry.name);
  return out;
}

const SystemEntry* SystemRegistry::find(const std::string& name_or_alias) const {
  for (const SystemEntry& entry : entries_) {
    if (entry.name == name_or_alias) return &entry;
    for (const std::string& alias : entry.dynobench_types) {
      if (alias == name_or_alias) return &entry;
    }
  }
  return nullptr;
}

const SystemEntry& SystemRegistry::require(const std::string& name_or_alias) const {
  if (const SystemEntry* entry = find(name_or_alias)) return *entry;
  // Only command-line options name systems outside a file (scenarios check theirs themselves).
  throw InputError("--system", "system", fmt::format("unknown system '{}' (known: {})", name_or_alias, fmt::join(names(), ", ")));
}

std::shared_ptr<const System> SystemRegistry::makeDefault(const std::string& name_or_alias) const {
  const SystemEntry& entry = require(name_or_alias);
  const std::lock_guard lock(defaults_mutex_);
  std::shared_ptr<const System>& cached = defaults_[name_or_alias];
  if (!cached) {
    cached = entry.factory(asAskedFor(YAML::Load(std::string(entry.default_model_yaml)), entry, name_or_alias),
                           embeddedSource(entry));
  }
  return cached;
}

std::shared_ptr<const System> SystemRegistry::makeFromModelFile(const std::string& name_or_alias,
                                                                const std::string& model_path) const {
  const SystemEntry& entry = require(name_or_alias);
  return withYamlErrorsAsInputErrors(model_path, [&] {
    return entry.factory(asAskedFor(loadModelOverDefaults(entry, model_path), entry, name_or_alias), model_path);
  });
}

void registerBuiltinSystems(SystemRegistry& registry) {
  registry.add(diffDriveEntry());
  registry.add(officialUnicycleEntry());
  registry.add(unicycleEntry());
  registry.add(carWithTrailerEntry());
  registry.add(officialCarWithTrailerEntry());
  registry.add(treadedVehicleEntry());
  registry.add(quadrotor6dEntry());
}

SystemRegistry& systemRegistry() {
  // A registry holds a mutex and cannot be moved, so it registers in its own constructor.
  struct BuiltinRegistry : SystemRegistry {
    BuiltinRegistry() { registerBuiltinSystems(*this); }
  };
  static BuiltinRegistry registry;
  return registry;
}

}  // namespace bboe
