// beta_biased (paper Sec. III-B): the best edge, then every N-th of beta_near_sorted, tried in
// that order until one is valid. Skipping N neighbours of a colliding edge avoids retrying
// edges that likely hit the same obstacle.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class BiasedSkipN final : public EdgeSelection {
 public:
  explicit BiasedSkipN(const SelectionOptions& o) : o_(o) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng&) const override {
    return firstValidOfRanks(candidates, 0, rankSkip(candidates.size(), o_));
  }

 private:
  SelectionOptions o_;
};

}  // namespace

EdgeSelectionEntry biasedSkipNEntry() {
  return {"biased_skip_n", "beta_biased: ranks 0, N, 2N, ... (or 0, |near|/M, ... when M is set) of the near edges sorted by end distance to the target",
          {kSkipN, kRanksM},
          [](const SelectionOptions& o) { return std::make_unique<BiasedSkipN>(o); }};
}

}  // namespace bboe
