#pragma once
// The trials of a manifest: every (scenario, planner configuration, trial index), each with a
// seed and a key that depend on nothing else, so results do not depend on thread count, on
// run order, or on which trials an interrupted sweep had already finished.

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/manifest.h"

namespace bboe {

struct TrialSpec {
  std::size_t scenario_index = 0;
  std::size_t config_index = 0;
  int trial = 0;
  std::uint64_t seed = 0;
  std::string key;  // "<scenario>/<configuration>/<trial>": unique within a manifest
};

// The seed of one trial, from the base seed and hashes of the scenario's and configuration's
// labels (not their positions: reordering a manifest keeps every trial's seed).
std::uint64_t trialSeed(std::uint64_t base_seed, const std::string& scenario_label, const std::string& config_label, int trial);

// Scenario-major, then configuration, then trial index.
std::vector<TrialSpec> enumerateTrials(const Manifest& manifest);

// The order a sweep runs its trials in: a permutation fixed by `seed` (Fisher-Yates on
// SplitMix64), so that the load beside a trial does not follow its planner or scenario, as it
// would in enumeration order. Results never depend on it (see above); resumes and shards are
// unaffected, as both work by key.
std::vector<TrialSpec> interleaved(std::vector<TrialSpec> trials, std::uint64_t seed);

// The key as a file name: characters other than [A-Za-z0-9._=,-] become '_', '/' becomes "__".
std::string trialFileStem(const std::string& key);

}  // namespace bboe
