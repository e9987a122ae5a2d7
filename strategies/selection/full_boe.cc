// BoE (Bundle of Edges): propagate every near edge and keep the valid one that ends closest
// to the target.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class FullBoe final : public EdgeSelection {
 public:
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng&) const override {
    thread_local std::vector<int> all;
    all.resize(candidates.size());
    for (int i = 0; i < candidates.size(); ++i) all[i] = i;
    return bestValidOf(candidates, all);
  }
};

}  // namespace

EdgeSelectionEntry fullBoeEntry() {
  return {"full_boe", "BoE: propagate every near edge, keep the valid one ending closest to the target",
          {},
          [](const SelectionOptions&) { return std::make_unique<FullBoe>(); }};
}

}  // namespace bboe
