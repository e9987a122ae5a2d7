#pragma once
// Experiment manifests (experiments/*.yaml): which scenarios, which planner configurations, how
// many trials, what budget. A planner parameter given as a list is swept; several lists make a
// grid, so one manifest entry can stand for many planner configurations.

#include <cstdint>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "framework/planning/planner.h"
#include "framework/smoothing/smoother.h"

namespace bboe {

// One scenario of a manifest: a file, or one member of a randomized family.
struct ManifestScenario {
  std::string label;  // unique within the manifest: `label`, else the file's stem, or "random_<difficulty>_s<seed>_<i>"
  std::string path;   // absolute or relative to the working directory; empty for random ones
  std::string random_difficulty;
  std::uint64_t random_seed = 0;
  int trials = 0;  // `{path: FILE, trials: N}`: this scenario's own trial count; 0: the manifest's

  bool isRandom() const { return path.empty(); }
};

// One planner configuration: a planner name and one value for each parameter it sets.
struct PlannerConfig {
  std::string planner;
  nlohmann::json params = nlohmann::json::object();  // key -> value, as the planner parsed it
  std::string label;  // "bboe" or "bboe[N=500,k_bias=0.85]": unique within the manifest
};

// The configuration's planner with its parameters set; `source` names the manifest in errors.
std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const std::string& source);

struct Manifest {
  std::string name;
  std::string source;  // the file it came from
  std::vector<ManifestScenario> scenarios;
  std::vector<PlannerConfig> planners;
  int trials = 1;
  double time_limit_s = 1.0;
  // An iteration budget as well as the time budget: with it, a run that stops on iterations is
  // reproducible bit for bit on any machine (tests use it).
  std::uint64_t max_iterations = std::numeric_limits<std::uint64_t>::max();
  // `smooth: true` or `smooth: {shortcut: true, shortcut_time: 0.05, refine: true,
  // max_time_increase: 0.05}`: smooth every validated solution (bboe smooth, the trial's seed
  // seeding the shortcuts) and record its figures. Absent or false: none.
  std::optional<SmoothingOptions> smooth;
  std::uint64_t seed = 1;

  // Everything that determines the results, in a canonical form: equal manifests (whatever
  // their comments or key order) give equal text, and its hash identifies a results folder.
  nlohmann::json canonical() const;
  std::uint64_t hash() const;
  int trialsOf(const ManifestScenario& scenario) const { return scenario.trials > 0 ? scenario.trials : trials; }
  std::size_t trialCount() const {
    std::size_t per_config = 0;
    for (const ManifestScenario& s : scenarios) per_config += static_cast<std::size_t>(trialsOf(s));
    return per_config * planners.size();
  }
};

// Parses and checks a manifest; scenario paths are resolved against the manifest's folder.
// Every problem (a missing or unknown key, a wrong type, an unknown planner or parameter, a
// value out of range, an empty list, duplicate scenarios or configurations) throws
// InputError(file, key) with the key spelled as a path, e.g. "planners[1].params.k_bias".
Manifest loadManifest(const std::string& path);
Manifest parseManifest(const std::string& yaml_text, const std::string& source, const std::string& base_dir);

}  // namespace bboe
