#include "framework/bundle/rank_table.h"

#include <gtest/gtest.h>

#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/bundle_test_support.h"
#include "framework/core/random.h"

namespace bboe {
namespace {

class RankTableTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = testing::builtinSystem("diff_drive");
  EdgeBundle bundle_ = generateBundle(*system_, {600, 5});
  BundleQuery query_{bundle_, *system_};
};

TEST_F(RankTableTest, HoldsTheExactSkipRanksAtEachCellCentre) {
  for (EdgeDirection direction : {EdgeDirection::kForward, EdgeDirection::kBackward}) {
    const RankTable table(query_, direction, 30, 64);
    ASSERT_EQ(table.ranksPerCell(), 20u);  // ranks 0, 30, ..., 570 of 600
    BundleQueryWorkspace ws;
    SplitMix64 rng(3);
    for (int trial = 0; trial < 200; ++trial) {
      // A target anywhere in the table's range; the entry must be the exact ranking at the
      // centre of the target's cell, so rank it there and compare.
      State target(3);
      const double r = std::exp(rng.uniform(std::log(0.03), std::log(15.0)));
      const double phi = rng.uniform(-3.14, 3.14);
      target << r * std::cos(phi), r * std::sin(phi), rng.uniform(-3.14, 3.14);
      const std::span<const std::uint32_t> entries = table.lookup(target);
      ASSERT_EQ(entries.size(), 20u);
      const State centre = RankTable::cellCentre(RankTable::cellOf(target[0], target[1], target[2]));
      EXPECT_EQ(RankTable::cellOf(centre[0], centre[1], centre[2]), RankTable::cellOf(target[0], target[1], target[2]));
      query_.beginRanking(State::Zero(3), centre, 0.0, direction, ws);
      for (std::size_t j = 0; j < entries.size(); ++j) ASSERT_EQ(entries[j], query_.rank(30 * j, ws).edge) << "rank " << 30 * j;
    }
  }
}

TEST_F(RankTableTest, AgreesWithTheExactRankingOnWhichEdgeIsBestNearTheCentre) {
  // Targets at distances of several metres, where the cells are wide but the best edge changes
  // slowly: the table's first entry must be among the exact ranking's first few.
  const RankTable table(query_, EdgeDirection::kForward, 30, 64);
  BundleQueryWorkspace ws;
  SplitMix64 rng(7);
  int within_top_five_percent = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    State target(3);
    target << rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(-3.0, 3.0);
    const std::uint32_t first = table.lookup(target)[0];
    query_.beginRanking(State::Zero(3), target, 0.0, EdgeDirection::kForward, ws);
    for (std::size_t k = 0; k < 30; ++k) {
      if (query_.rank(k, ws).edge == first) {
        ++within_top_five_percent;
        break;
      }
    }
  }
  EXPECT_GT(within_top_five_percent, trials * 3 / 4);
}

TEST_F(RankTableTest, SharedTablesAreKeyedByContent) {
  const auto a = sharedRankTable(query_, EdgeDirection::kForward, 30, 64);
  const auto b = sharedRankTable(query_, EdgeDirection::kForward, 30, 64);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_NE(a.get(), sharedRankTable(query_, EdgeDirection::kBackward, 30, 64).get());
  EXPECT_NE(a.get(), sharedRankTable(query_, EdgeDirection::kForward, 40, 64).get());
  const EdgeBundle other = generateBundle(*system_, {600, 6});
  const BundleQuery other_query(other, *system_);
  EXPECT_NE(a.get(), sharedRankTable(other_query, EdgeDirection::kForward, 30, 64).get());
}

}  // namespace
}  // namespace bboe
