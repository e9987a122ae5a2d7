// The reverse-tree expansion of the authors' code (RevPropUsingEdgeBundle, the is_forward=False
// branch of src/bboe.py): M = max(1, |near| / N) distinct random near edges (only untried ones
// with skip_tried), each propagated, keeping the valid one that ends closest to the target.
// best_of_k is the same with a fixed K.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class BestOfM final : public EdgeSelection {
 public:
  explicit BestOfM(SelectionOptions options) : options_(options) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng& rng) const override {
    thread_local std::vector<int> picks;
    const int n = static_cast<int>(candidates.size());
    sampleDistinct(n, ranksM(n, options_), rng, picks);
    return bestValidOf(candidates, picks);
  }

 private:
  SelectionOptions options_;
};

}  // namespace

EdgeSelectionEntry bestOfMEntry() {
  return {"best_of_m", "the authors' reverse tree: M (|near|/N unless set) random near edges, keep the valid one ending closest",
          [](const SelectionOptions& o) { return std::make_unique<BestOfM>(o); }};
}

}  // namespace bboe
