#include "framework/core/input_error.h"
#include "strategies/selection/edge_selection.h"

namespace bboe {

const std::vector<EdgeSelectionEntry>& edgeSelections() {
  static const std::vector<EdgeSelectionEntry> entries = {
      biasedSkipNEntry(),
      randomEdgesEntry(),
      bestOfKEntry(),
      bestOfMEntry(),
      fullBoeEntry(),
      randomSingleEntry(),
      rankTableSkipNEntry(),
  };
  return entries;
}

const EdgeSelectionEntry& edgeSelection(const std::string& name) {
  for (const EdgeSelectionEntry& e : edgeSelections())
    if (e.name == name) return e;
  throw InputError("strategy", name, "unknown edge-selection strategy");
}

std::unique_ptr<EdgeSelection> makeEdgeSelection(const std::string& name, const SelectionOptions& options) {
  return edgeSelection(name).make(options);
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
    if (auto e = candidates.tryEdge(candidates.ranked(rank).edge)) return e;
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
