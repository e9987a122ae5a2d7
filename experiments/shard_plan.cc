#include "experiments/shard_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <numeric>

#include "framework/core/input_error.h"

namespace bboe {

namespace {

bool parseInt(const std::string& text, int& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

ShardSpec parseShardSpec(const std::string& text, const std::string& source, const std::string& field) {
  const std::size_t slash = text.find('/');
  ShardSpec shard;
  if (slash == std::string::npos || !parseInt(text.substr(0, slash), shard.index) ||
      !parseInt(text.substr(slash + 1), shard.count) || shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw InputError(source, field, fmt::format("expected I/N with 0 <= I < N (e.g. 0/4), got '{}'", text));
  }
  return shard;
}

double trialBudget(const Manifest& manifest, const TrialSpec& /*trial*/) { return manifest.time_limit_s; }

std::vector<TrialSpec> shardTrials(const Manifest& manifest, const ShardSpec& shard) {
  const std::vector<TrialSpec> all = enumerateTrials(manifest);
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return trialBudget(manifest, all[a]) > trialBudget(manifest, all[b]);
  });
  std::vector<double> load(static_cast<std::size_t>(shard.count), 0.0);
  std::vector<bool> mine(all.size(), false);
  for (std::size_t i : order) {
    const auto lightest = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[lightest] += trialBudget(manifest, all[i]);
    mine[i] = static_cast<int>(lightest) == shard.index;
  }
  std::vector<TrialSpec> trials;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (mine[i]) trials.push_back(all[i]);
  }
  return trials;
}

}  // namespace bboe
