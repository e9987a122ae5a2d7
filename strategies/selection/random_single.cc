// RandomPropUsingEdgeBundle (paper Alg. 3): one uniformly random near edge.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class RandomSingle final : public EdgeSelection {
 public:
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng& rng) const override {
    if (candidates.size() == 0) return std::nullopt;
    return candidates.tryEdge(candidates.at(static_cast<int>(rng.uniformIndex(candidates.size()))).edge);
  }
};

}  // namespace

EdgeSelectionEntry randomSingleEntry() {
  return {"random_single", "Alg. 3: one random near edge",
          {},
          [](const SelectionOptions&) { return std::make_unique<RandomSingle>(); }};
}

}  // namespace bboe
