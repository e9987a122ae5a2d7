#include "strategies/selection/edge_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <tuple>

namespace bboe {
namespace {

// A hand-made beta_near: edge p ends at distance distances[p]; only `valid` edges propagate.
class FakeCandidates final : public EdgeCandidates {
 public:
  FakeCandidates(std::vector<double> distances, std::set<int> valid)
      : distances_(std::move(distances)), valid_(std::move(valid)), order_(distances_.size()) {
    std::iota(order_.begin(), order_.end(), 0);
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return distances_[a] < distances_[b]; });
  }
  int size() const override { return static_cast<int>(distances_.size()); }
  Candidate ranked(int k, int) override { return at(order_[k]); }
  Candidate at(int i) const override { return {static_cast<std::uint32_t>(i), distances_[i]}; }
  std::optional<Expansion> tryEdge(std::uint32_t p) override {
    tried.push_back(static_cast<int>(p));
    if (!valid_.count(static_cast<int>(p))) return std::nullopt;
    Expansion e;
    e.steps = static_cast<int>(p);  // identifies the edge in the assertions
    return e;
  }
  int positionOfRank(int k) const { return order_[k]; }
  int rankOf(int p) const { return static_cast<int>(std::find(order_.begin(), order_.end(), p) - order_.begin()); }

  std::vector<int> tried;

 private:
  std::vector<double> distances_;
  std::set<int> valid_;
  std::vector<int> order_;
};

// Twelve edges whose distances are a permutation, so ranks differ from positions.
std::vector<double> twelveDistances() { return {7, 3, 11, 0, 5, 9, 1, 10, 2, 8, 4, 6}; }

TEST(BiasedSkipN, TriesRanksZeroNTwoN) {
  FakeCandidates c(twelveDistances(), {});
  Rng rng(1);
  const auto selection = makeEdgeSelection("biased_skip_n", {{{"N", 4}}});
  EXPECT_FALSE(selection->select(c, rng).has_value());  // NULL when every edge collides
  std::vector<int> ranks;
  for (int p : c.tried) ranks.push_back(c.rankOf(p));
  EXPECT_EQ(ranks, (std::vector<int>{0, 4, 8}));
}

TEST(BiasedSkipN, FallsThroughToTheNextBiasedEdgeOnCollision) {
  const std::vector<double> d = twelveDistances();
  FakeCandidates probe(d, {});
  const int rank4 = probe.positionOfRank(4);
  const int rank8 = probe.positionOfRank(8);
  FakeCandidates c(d, {rank4, rank8});
  Rng rng(1);
  const auto e = makeEdgeSelection("biased_skip_n", {{{"N", 4}}})->select(c, rng);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->steps, rank4);
  EXPECT_EQ(c.tried.size(), 2u);
}

TEST(RandomEdges, DrawsMDistinctNearEdges) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    FakeCandidates c(twelveDistances(), {});
    Rng rng(seed);
    EXPECT_FALSE(makeEdgeSelection("random", {{{"N", 4}}})->select(c, rng).has_value());
    ASSERT_EQ(c.tried.size(), 3u);  // M = 12 / 4
    EXPECT_EQ(std::set<int>(c.tried.begin(), c.tried.end()).size(), 3u);
    for (int p : c.tried) EXPECT_TRUE(p >= 0 && p < 12);
  }
}

TEST(RandomEdges, CoversTheWholeNeighbourhoodOverManyDraws) {
  std::set<int> seen;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    FakeCandidates c(twelveDistances(), {});
    Rng rng(seed);
    makeEdgeSelection("random", {{{"N", 4}}})->select(c, rng);
    seen.insert(c.tried.begin(), c.tried.end());
  }
  EXPECT_EQ(seen.size(), 12u);
}

TEST(RandomEdges, AtLeastOneEdgeWhenNearSetIsSmallerThanN) {
  FakeCandidates c({1.0, 2.0, 3.0}, {});
  Rng rng(3);
  makeEdgeSelection("random", {{{"N", 500}}})->select(c, rng);
  EXPECT_EQ(c.tried.size(), 1u);
}

TEST(BestOfK, EvaluatesKAndKeepsTheClosestValid) {
  FakeCandidates c(twelveDistances(), {0, 1, 2, 4, 5, 7, 9, 11});
  Rng rng(5);
  const auto e = makeEdgeSelection("best_of_k", {{{"K", 6}}})->select(c, rng);
  ASSERT_EQ(c.tried.size(), 6u);
  ASSERT_TRUE(e.has_value());
  const std::set<int> valid = {0, 1, 2, 4, 5, 7, 9, 11};
  double best = 1e9;
  for (int p : c.tried)
    if (valid.count(p)) best = std::min(best, twelveDistances()[p]);
  EXPECT_EQ(twelveDistances()[e->steps], best);
}

TEST(FullBoe, PropagatesEveryEdgeAndKeepsTheClosestValid) {
  FakeCandidates c(twelveDistances(), {0, 2, 5});
  Rng rng(1);
  const auto e = makeEdgeSelection("full_boe", {})->select(c, rng);
  EXPECT_EQ(c.tried.size(), 12u);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->steps, 0);  // distances 7, 11, 9: position 0 is closest
}

// The authors' reverse tree: |near| / N random edges, but |near| / 5 when N <= 1 (their guard,
// which only their quadrotor's N = 1 meets), and M itself when set.
TEST(BestOfM, DividesByNAndByFiveWhenNIsOne) {
  for (const auto& [n, m, expected] : {std::tuple{4, 0, 3u}, std::tuple{1, 0, 2u}, std::tuple{1, 7, 7u}}) {
    FakeCandidates c(twelveDistances(), {});
    Rng rng(3);
    makeEdgeSelection("best_of_m", {{{"N", n}, {"M", m}}})->select(c, rng);
    EXPECT_EQ(c.tried.size(), expected) << "N " << n << " M " << m;
  }
}

TEST(RandomSingle, TriesExactlyOneEdge) {
  FakeCandidates c(twelveDistances(), {});
  Rng rng(9);
  EXPECT_FALSE(makeEdgeSelection("random_single", {})->select(c, rng).has_value());
  EXPECT_EQ(c.tried.size(), 1u);
}

TEST(EdgeSelectionRegistry, RejectsUnknownNames) {
  EXPECT_ANY_THROW(makeEdgeSelection("nope", {}));
}

}  // namespace
}  // namespace bboe

namespace bboe {
namespace {

// The shuffle sampleDistinct must reproduce draw for draw: a partial Fisher-Yates over [0, n).
std::vector<int> fullShuffleSample(int n, int count, Rng& rng) {
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
  count = std::min(count, n);
  for (int i = 0; i < count; ++i) std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(i) + rng.uniformIndex(n - i)]);
  all.resize(static_cast<std::size_t>(count));
  return all;
}

TEST(SampleDistinct, DrawsWhatAFullShuffleDrawsAtAnySize) {
  for (const int n : {1, 7, 100, 10000, 1000000}) {
    for (const int count : {0, 1, 5, 20, 100, 2000}) {
      Rng a(static_cast<std::uint64_t>(n * 31 + count)), b(static_cast<std::uint64_t>(n * 31 + count));
      std::vector<int> picks;
      sampleDistinct(n, count, a, picks);
      EXPECT_EQ(picks, fullShuffleSample(n, count, b)) << "n " << n << " count " << count;
      EXPECT_EQ(a.uniform01(), b.uniform01()) << "the streams must stay in step";
    }
  }
}

}  // namespace
}  // namespace bboe
