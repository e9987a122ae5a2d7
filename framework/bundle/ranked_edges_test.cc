#include "framework/bundle/ranked_edges.h"

#include <gtest/gtest.h>

#include "framework/core/random.h"

namespace bboe {
namespace {

// Candidates with many exact ties, so the edge-index tie break matters.
void fill(RankedEdges& ranked, std::size_t count, std::uint64_t seed) {
  SplitMix64 rng(seed);
  ranked.reset(count);
  for (std::size_t i = 0; i < count; ++i) {
    ranked.candidates()[i] = {static_cast<double>(rng.uniformInt(0, 40)), static_cast<std::uint32_t>(count - i)};
  }
}

std::vector<RankedCandidate> fullySorted(std::size_t count, std::uint64_t seed) {
  RankedEdges ranked;
  fill(ranked, count, seed);
  ranked.sortAll();
  std::vector<RankedCandidate> sorted;
  for (std::size_t k = 0; k < count; ++k) sorted.push_back(ranked.rank(k));
  return sorted;
}

TEST(RankedEdgesTest, StridedRanksMatchTheFullSort) {
  const std::vector<RankedCandidate> sorted = fullySorted(1000, 9);
  for (std::size_t stride : {1u, 7u, 50u}) {
    RankedEdges lazy;
    fill(lazy, 1000, 9);
    for (std::size_t k = 0; k < 1000; k += stride) EXPECT_EQ(lazy.rank(k), sorted[k]) << "rank " << k;
  }
}

TEST(RankedEdgesTest, RanksAskedInAnyOrderMatchTheFullSort) {
  const std::vector<RankedCandidate> sorted = fullySorted(500, 4);
  RankedEdges lazy;
  fill(lazy, 500, 4);
  SplitMix64 rng(11);
  for (int query = 0; query < 2000; ++query) {
    const auto k = static_cast<std::size_t>(rng.uniformInt(0, 499));
    ASSERT_EQ(lazy.rank(k), sorted[k]) << "rank " << k << " at query " << query;
  }
}

TEST(RankedEdgesTest, TiesAreBrokenByEdgeIndex) {
  RankedEdges ranked;
  ranked.reset(3);
  ranked.candidates() = {{1.0, 9}, {1.0, 2}, {1.0, 5}};
  EXPECT_EQ(ranked.rank(0).edge, 2u);
  EXPECT_EQ(ranked.rank(2).edge, 9u);
  EXPECT_EQ(ranked.rank(1).edge, 5u);
}

TEST(RankedEdgesTest, ResetStartsAFreshRanking) {
  RankedEdges ranked;
  fill(ranked, 100, 1);
  ranked.sortAll();
  fill(ranked, 100, 2);
  EXPECT_EQ(ranked.rank(0), fullySorted(100, 2)[0]);
  EXPECT_EQ(ranked.rank(99), fullySorted(100, 2)[99]);
}

}  // namespace
}  // namespace bboe

namespace bboe {
namespace {

TEST(RankedEdgesTest, AssignRanksLikeFillingCandidates) {
  SplitMix64 rng(21);
  std::vector<double> distances(800);
  std::vector<std::uint32_t> edges(800);
  for (std::size_t i = 0; i < distances.size(); ++i) {
    distances[i] = static_cast<double>(rng.uniformInt(0, 60));
    edges[i] = static_cast<std::uint32_t>(3 * i + 1);
  }
  RankedEdges filled, assigned;
  filled.reset(distances.size());
  for (std::size_t i = 0; i < distances.size(); ++i) filled.candidates()[i] = {distances[i], edges[i]};
  assigned.assign(distances.data(), edges.data(), distances.size());
  filled.sortAll();
  for (std::size_t k : {0u, 1u, 37u, 400u, 799u}) EXPECT_EQ(assigned.rank(k), filled.rank(k)) << "rank " << k;
}

}  // namespace
}  // namespace bboe
