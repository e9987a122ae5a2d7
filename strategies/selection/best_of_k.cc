// Strategies that propagate some random near edges and expand along the valid one that ends
// closest to the target:
// - best_of_k, the ablations' "without the strategy" (paper Sec. IV-C): K edges;
// - best_of_m, the reverse tree of the authors' code (RevPropUsingEdgeBundle, the
//   is_forward=False branch of src/bboe.py): M = max(1, |near| / N) edges, untried ones only
//   when skip_tried is on.
#include <functional>

#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class BestOfRandom final : public EdgeSelection {
 public:
  explicit BestOfRandom(std::function<int(int)> count) : count_(std::move(count)) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng& rng) const override {
    thread_local std::vector<int> picks;
    const int n = static_cast<int>(candidates.size());
    sampleDistinct(n, count_(n), rng, picks);
    return bestValidOf(candidates, picks);
  }

 private:
  std::function<int(int)> count_;  // how many edges, of n near ones
};

}  // namespace

EdgeSelectionEntry bestOfKEntry() {
  return {"best_of_k", "evaluate K random near edges, keep the valid one ending closest to the target",
          {kBestOfK},
          [](const SelectionOptions& o) { return std::make_unique<BestOfRandom>([k = o.integer(kBestOfK.name)](int) { return k; }); }};
}

EdgeSelectionEntry bestOfMEntry() {
  return {"best_of_m", "the authors' reverse tree: M (|near|/N unless set) random near edges, keep the valid one ending closest",
          {kSkipN, kRanksM},
          [](const SelectionOptions& o) { return std::make_unique<BestOfRandom>([o](int n) { return ranksM(n, o); }); }};
}

}  // namespace bboe
