// beta_random (paper Sec. III-B, Alg. 2 line 4): M = |beta_near| / N distinct edges drawn
// uniformly from all of beta_near_sorted (the text's reading; see docs/design-notes.md), tried in draw order.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class RandomEdges final : public EdgeSelection {
 public:
  explicit RandomEdges(const SelectionOptions& o) : o_(o) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng& rng) const override {
    thread_local std::vector<int> picks;
    sampleDistinct(candidates.size(), ranksM(candidates.size(), o_), rng, picks);
    for (int p : picks) {
      if (auto e = candidates.tryEdge(candidates.at(p).edge)) return e;
    }
    return std::nullopt;
  }

 private:
  SelectionOptions o_;
};

}  // namespace

EdgeSelectionEntry randomEdgesEntry() {
  return {"random", "beta_random: M (|near|/N unless set) distinct random near edges, tried in draw order",
          {kSkipN, kRanksM},
          [](const SelectionOptions& o) { return std::make_unique<RandomEdges>(o); }};
}

}  // namespace bboe
