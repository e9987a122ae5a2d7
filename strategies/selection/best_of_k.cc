// The ablations' "without the strategy" (paper Sec. IV-C): evaluate K random near edges and
// expand along the valid one that ends closest to the target.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class BestOfK final : public EdgeSelection {
 public:
  explicit BestOfK(int k) : k_(k) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng& rng) const override {
    thread_local std::vector<int> picks;
    sampleDistinct(candidates.size(), k_, rng, picks);
    return bestValidOf(candidates, picks);
  }

 private:
  int k_;
};

}  // namespace

EdgeSelectionEntry bestOfKEntry() {
  return {"best_of_k", "evaluate K random near edges, keep the valid one ending closest to the target",
          [](const SelectionOptions& o) { return std::make_unique<BestOfK>(o.best_of_k); }};
}

}  // namespace bboe
