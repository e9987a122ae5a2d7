#include "framework/bundle/ranked_edges.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/core/random.h"

namespace bboe {
namespace {

// Candidates with many exact ties, so the edge-index tie break matters; edges descending, so
// the ranking must restore edge order itself. The data must outlive the ranking.
struct Candidates {
  std::vector<double> distances;
  std::vector<std::uint32_t> edges;
};

Candidates makeCandidates(std::size_t count, std::uint64_t seed) {
  SplitMix64 rng(seed);
  Candidates c;
  for (std::size_t i = 0; i < count; ++i) {
    c.distances.push_back(static_cast<double>(rng.uniformInt(0, 40)));
    c.edges.push_back(static_cast<std::uint32_t>(count - i));
  }
  return c;
}

void fill(RankedEdges& ranked, const Candidates& c) { ranked.assign(c.distances.data(), c.edges.data(), c.edges.size()); }

std::vector<RankedCandidate> fullySorted(std::size_t count, std::uint64_t seed) {
  const Candidates c = makeCandidates(count, seed);
  RankedEdges ranked;
  fill(ranked, c);
  ranked.sortAll();
  std::vector<RankedCandidate> sorted;
  for (std::size_t k = 0; k < count; ++k) sorted.push_back(ranked.rank(k));
  return sorted;
}

TEST(RankedEdgesTest, StridedRanksMatchTheFullSort) {
  const std::vector<RankedCandidate> sorted = fullySorted(1000, 9);
  for (std::size_t stride : {1u, 7u, 50u}) {
    const Candidates c = makeCandidates(1000, 9);
    RankedEdges lazy;
    fill(lazy, c);
    for (std::size_t k = 0; k < 1000; k += stride) EXPECT_EQ(lazy.rank(k), sorted[k]) << "rank " << k;
  }
}

// Distances over nine decades (buckets a wide shift apart) and a count that is not a multiple
// of the filter's eight lanes; the stride announced as beta_biased announces it, then ranks
// inside and outside the gathered buckets asked in any order.
TEST(RankedEdgesTest, AnnouncedStridesMatchTheFullSort) {
  SplitMix64 rng(5);
  std::vector<double> distances;
  for (int i = 0; i < 2003; ++i) distances.push_back(std::pow(10.0, rng.uniform(-6.0, 3.0)) * (i % 9 == 0 ? 0.0 : 1.0));
  RankedEdges sorted;
  sorted.assign(distances.data(), nullptr, distances.size());
  sorted.sortAll();
  for (std::size_t stride : {1u, 7u, 100u, 667u}) {
    RankedEdges lazy;
    lazy.assign(distances.data(), nullptr, distances.size());
    for (std::size_t k = stride; k < distances.size(); k += stride) ASSERT_EQ(lazy.rank(k, stride), sorted.rank(k)) << "rank " << k;
    for (int query = 0; query < 200; ++query) {
      const auto k = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(distances.size()) - 1));
      ASSERT_EQ(lazy.rank(k, query % 3 == 0 ? stride : 0), sorted.rank(k)) << "rank " << k;
    }
  }
}

TEST(RankedEdgesTest, RanksAskedInAnyOrderMatchTheFullSort) {
  const std::vector<RankedCandidate> sorted = fullySorted(500, 4);
  const Candidates c = makeCandidates(500, 4);
  RankedEdges lazy;
  fill(lazy, c);
  SplitMix64 rng(11);
  for (int query = 0; query < 2000; ++query) {
    const auto k = static_cast<std::size_t>(rng.uniformInt(0, 499));
    ASSERT_EQ(lazy.rank(k), sorted[k]) << "rank " << k << " at query " << query;
  }
}

TEST(RankedEdgesTest, TiesAreBrokenByEdgeIndex) {
  const std::vector<double> distances = {1.0, 1.0, 1.0};
  const std::vector<std::uint32_t> edges = {9, 2, 5};
  RankedEdges ranked;
  ranked.assign(distances.data(), edges.data(), 3);
  EXPECT_EQ(ranked.rank(0).edge, 2u);
  EXPECT_EQ(ranked.rank(2).edge, 9u);
  EXPECT_EQ(ranked.rank(1).edge, 5u);
}

TEST(RankedEdgesTest, ResetStartsAFreshRanking) {
  const Candidates first = makeCandidates(100, 1), second = makeCandidates(100, 2);
  RankedEdges ranked;
  fill(ranked, first);
  ranked.sortAll();
  fill(ranked, second);
  EXPECT_EQ(ranked.rank(0), fullySorted(100, 2)[0]);
  EXPECT_EQ(ranked.rank(99), fullySorted(100, 2)[99]);
}

}  // namespace
}  // namespace bboe

namespace bboe {
namespace {

TEST(RankedEdgesTest, NullEdgesMeanPositions) {
  const std::vector<double> distances = {4.0, 1.0, 9.0, 1.0};
  RankedEdges ranked;
  ranked.assign(distances.data(), nullptr, distances.size());
  EXPECT_EQ(ranked.rank(0), (RankedCandidate{1.0, 1}));
  EXPECT_EQ(ranked.rank(1), (RankedCandidate{1.0, 3}));
  EXPECT_EQ(ranked.rank(3), (RankedCandidate{9.0, 2}));
  EXPECT_EQ(ranked.at(0), (RankedCandidate{4.0, 0}));
}

}  // namespace
}  // namespace bboe
