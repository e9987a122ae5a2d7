// Strategies that propagate some random near edges and expand along the valid one that ends
// closest to the target:
// - best_of_k, the ablations' "without the strategy" (paper Sec. IV-C): K edges;
// - best_of_m, the reverse tree of the authors' code (RevPropUsingEdgeBundle, the
//   is_forward=False branch of src/bboe.py): M = max(1, |near| / N) edges, untried ones only
//   when skip_tried is on. For N <= 1 the authors divide by 5 instead, so that one call does
//   not use up the node (their "bug guard", met only by their quadrotor's N = 1); they divide
//   the node's cached edges, tried ones included, and this divides the candidates.
#include <algorithm>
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

int reverseRanks(int near_count, const SelectionOptions& o) {
  constexpr int kGuardDivisor = 5;
  if (o.integer(kRanksM.name) == 0 && o.integer(kSkipN.name) <= 1) return std::max(1, near_count / kGuardDivisor);
  return ranksM(near_count, o);
}

}  // namespace

EdgeSelectionEntry bestOfKEntry() {
  return {"best_of_k", "evaluate K random near edges, keep the valid one ending closest to the target",
          {kBestOfK},
          [](const SelectionOptions& o) { return std::make_unique<BestOfRandom>([k = o.integer(kBestOfK.name)](int) { return k; }); }};
}

EdgeSelectionEntry bestOfMEntry() {
  return {"best_of_m", "the authors' reverse tree: M (|near|/N unless set) random near edges, keep the valid one ending closest",
          {kSkipN, kRanksM},
          [](const SelectionOptions& o) { return std::make_unique<BestOfRandom>([o](int n) { return reverseRanks(n, o); }); }};
}

}  // namespace bboe
