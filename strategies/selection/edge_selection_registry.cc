#include "strategies/selection/edge_selection.h"

#include <stdexcept>

#include "framework/core/input_error.h"

namespace bboe {

const StrategyParam kSkipN{"N", 500, 1, 1000000, true, "the skip of beta_biased: ranks 0, N, 2N, ...; M = |near| / N"};
const StrategyParam kRanksM{"M", 0, 0, 1000000, true,
                            "ranks of beta_biased and size of beta_random; 0: the paper's M = |near| / N, else the skip is |near| / M"};
const StrategyParam kBestOfK{"K", 100, 1, 1000000, true, "edges evaluated by best_of_k"};

double SelectionOptions::at(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw std::logic_error("edge-selection parameter not declared by the strategy: " + name);
  return it->second;
}

int ranksM(int near_count, const SelectionOptions& o) {
  const int m = o.integer(kRanksM.name);
  return m > 0 ? m : skipMultiple(near_count, o.integer(kSkipN.name));
}

int rankSkip(int near_count, const SelectionOptions& o) {
  const int m = o.integer(kRanksM.name);
  return m > 0 ? skipMultiple(near_count, m) : o.integer(kSkipN.name);
}

// The built-in strategies, one registration line each: the entry function its file defines,
// declared and registered from this one list.
#define BBOE_BUILTIN_STRATEGIES(X) \
  X(biasedSkipNEntry)              \
  X(randomEdgesEntry)              \
  X(bestOfKEntry)                  \
  X(bestOfMEntry)                  \
  X(fullBoeEntry)                  \
  X(randomSingleEntry)             \
  X(rankTableSkipNEntry)

#define BBOE_DECLARE_STRATEGY(entry) EdgeSelectionEntry entry();
BBOE_BUILTIN_STRATEGIES(BBOE_DECLARE_STRATEGY)

NamedRegistry<EdgeSelectionEntry>& edgeSelectionRegistry() {
  static NamedRegistry<EdgeSelectionEntry> registry = [] {
    NamedRegistry<EdgeSelectionEntry> r("edge-selection strategy");
#define BBOE_ADD_STRATEGY(entry) r.add(entry());
    BBOE_BUILTIN_STRATEGIES(BBOE_ADD_STRATEGY)
    return r;
  }();
  return registry;
}

const EdgeSelectionEntry& edgeSelection(const std::string& name) { return edgeSelectionRegistry().require(name, "strategy"); }

std::unique_ptr<EdgeSelection> makeEdgeSelection(const std::string& name, const SelectionOptions& options) {
  const EdgeSelectionEntry& entry = edgeSelection(name);
  SelectionOptions complete = options;
  for (const StrategyParam& p : entry.params) complete.values.emplace(p.name, p.default_value);
  return entry.make(complete);
}

std::optional<Expansion> bestValidOf(EdgeCandidates& candidates, const std::vector<int>& positions) {
  std::optional<Expansion> best;
  double best_distance = 0.0;
  for (int p : positions) {
    const Candidate c = candidates.at(p);
    // Every candidate is propagated, as BoE does: evaluating all of them is the cost these
    // strategies are measured for (trying them in rank order would find the same edge sooner).
    auto e = candidates.tryEdge(c.edge);
    if (e && (!best || c.squared_distance < best_distance)) {
      best = std::move(e);
      best_distance = c.squared_distance;
    }
  }
  return best;
}

std::optional<Expansion> firstValidOfRanks(EdgeCandidates& candidates, int first, int skip) {
  for (int rank = first; rank < candidates.size(); rank += skip) {
    if (auto e = candidates.tryEdge(candidates.ranked(rank, skip).edge)) return e;
  }
  return std::nullopt;
}

void sampleDistinct(int n, int count, Rng& rng, std::vector<int>& out) {
  count = std::max(0, std::min(count, n));
  out.resize(static_cast<std::size_t>(count));
  // The partial Fisher-Yates shuffle of the identity [0, n), with only the entries its swaps
  // displaced held (position, value): the same draws and picks as shuffling a full array, in
  // O(count^2) instead of O(n), which matters at 1M near edges.
  if (static_cast<long long>(count) * count >= n) {  // the plain shuffle is cheaper then
    thread_local std::vector<int> all;
    all.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
    for (int i = 0; i < count; ++i) std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(i) + rng.uniformIndex(n - i)]);
    std::copy(all.begin(), all.begin() + count, out.begin());
    return;
  }
  thread_local std::vector<std::pair<int, int>> displaced;
  displaced.clear();
  const auto slot = [](int position) -> std::pair<int, int>* {
    for (auto& entry : displaced) {
      if (entry.first == position) return &entry;
    }
    displaced.push_back({position, position});
    return &displaced.back();
  };
  for (int i = 0; i < count; ++i) {
    const int j = i + static_cast<int>(rng.uniformIndex(n - i));
    std::pair<int, int>* a = slot(i);
    std::pair<int, int>* b = slot(j);  // may reallocate: look a up again below
    a = slot(i);
    std::swap(a->second, b->second);
    out[static_cast<std::size_t>(i)] = a->second;
  }
}

}  // namespace bboe
