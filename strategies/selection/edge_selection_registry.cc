#include "framework/core/input_error.h"
#include "strategies/selection/edge_selection.h"

namespace bboe {

const std::vector<EdgeSelectionEntry>& edgeSelections() {
  static const std::vector<EdgeSelectionEntry> entries = {
      biasedSkipNEntry(),
      randomEdgesEntry(),
      bestOfKEntry(),
      fullBoeEntry(),
      randomSingleEntry(),
      rankTableSkipNEntry(),
  };
  return entries;
}

std::unique_ptr<EdgeSelection> makeEdgeSelection(const std::string& name, const SelectionOptions& options) {
  for (const EdgeSelectionEntry& e : edgeSelections())
    if (e.name == name) return e.make(options);
  throw InputError("strategy", name, "unknown edge-selection strategy");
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

void sampleDistinct(int n, int count, Rng& rng, std::vector<int>& out) {
  out.resize(n);
  for (int i = 0; i < n; ++i) out[i] = i;
  count = std::min(count, n);
  for (int i = 0; i < count; ++i) std::swap(out[i], out[i + rng.uniformIndex(n - i)]);
  out.resize(count);
}

}  // namespace bboe
