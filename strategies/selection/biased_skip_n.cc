// beta_biased (paper Sec. III-B): the best edge, then every N-th of beta_near_sorted, tried in
// that order until one is valid. Skipping N neighbours of a colliding edge avoids retrying
// edges that likely hit the same obstacle.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class BiasedSkipN final : public EdgeSelection {
 public:
  explicit BiasedSkipN(int n) : n_(n) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng&) const override {
    for (int rank = 0; rank < candidates.size(); rank += n_) {
      if (auto e = candidates.tryEdge(candidates.ranked(rank).edge)) return e;
    }
    return std::nullopt;
  }

 private:
  int n_;
};

}  // namespace

EdgeSelectionEntry biasedSkipNEntry() {
  return {"biased_skip_n", "beta_biased: ranks 0, N, 2N, ... of the near edges sorted by end distance to the target",
          [](const SelectionOptions& o) { return std::make_unique<BiasedSkipN>(o.skip_n); }};
}

}  // namespace bboe
