#include "experiments/trial_plan.h"

#include <fmt/format.h>

#include <cctype>
#include <utility>

#include "framework/bundle/checksum.h"
#include "framework/core/random.h"

namespace bboe {
namespace {

std::uint64_t labelHash(const std::string& label) { return bundleChecksum(label.data(), label.size()); }

}  // namespace

std::uint64_t trialSeed(std::uint64_t base_seed, const std::string& scenario_label, const std::string& config_label, int trial) {
  const std::uint64_t per_scenario = deriveSeed(base_seed, labelHash(scenario_label));
  const std::uint64_t per_config = deriveSeed(per_scenario, labelHash(config_label));
  return deriveSeed(per_config, static_cast<std::uint64_t>(trial));
}

std::vector<TrialSpec> enumerateTrials(const Manifest& manifest) {
  std::vector<TrialSpec> trials;
  trials.reserve(manifest.trialCount());
  for (std::size_t s = 0; s < manifest.scenarios.size(); ++s) {
    for (std::size_t c = 0; c < manifest.planners.size(); ++c) {
      for (int t = 0; t < manifest.trialsOf(manifest.scenarios[s]); ++t) {
        const std::string& scenario = manifest.scenarios[s].label;
        const std::string& config = manifest.planners[c].label;
        trials.push_back({s, c, t, trialSeed(manifest.seed, scenario, config, t), fmt::format("{}/{}/{}", scenario, config, t)});
      }
    }
  }
  return trials;
}

std::vector<TrialSpec> interleaved(std::vector<TrialSpec> trials, std::uint64_t seed) {
  // A stream of its own: the run order must not share draws with any trial's seed.
  constexpr std::uint64_t kRunOrderStream = 0x52554E4F52444552ull;  // "RUNORDER"
  SplitMix64 rng = SplitMix64::forElement(seed, kRunOrderStream);
  for (std::size_t i = trials.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(i) - 1));
    std::swap(trials[i - 1], trials[j]);
  }
  return trials;
}

std::string trialFileStem(const std::string& key) {
  std::string stem;
  for (const char ch : key) {
    if (ch == '/') stem += "__";
    else if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '=' || ch == ',' || ch == '-') stem += ch;
    else stem += '_';
  }
  return stem;
}

}  // namespace bboe
