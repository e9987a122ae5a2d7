// Beyond the paper: beta_biased read from a precomputed rank table (framework/bundle/
// rank_table.h) instead of ranked per expansion, then, if every table entry failed, the exact
// ranks that follow. Without a table (bundles with non-pose components) it is biased_skip_n.
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

class RankTableSkipN final : public EdgeSelection {
 public:
  explicit RankTableSkipN(const SelectionOptions& o) : o_(o) {}
  bool wantsRankTable() const override { return true; }
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng&) const override {
    const int skip = rankSkip(candidates.size(), o_);
    int rank = 0;
    for (const std::uint32_t edge : candidates.tableRanks()) {
      if (auto e = candidates.tryEdge(edge)) return e;
      rank += skip;
    }
    return firstValidOfRanks(candidates, rank, skip);
  }

 private:
  SelectionOptions o_;
};

}  // namespace

EdgeSelectionEntry rankTableSkipNEntry() {
  return {"rank_table_skip_n", "beyond the paper: beta_biased looked up per cell of the target's relative pose, then exact ranks",
          {kSkipN, kRanksM},
          [](const SelectionOptions& o) { return std::make_unique<RankTableSkipN>(o); }};
}

}  // namespace bboe
