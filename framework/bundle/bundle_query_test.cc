#include "framework/bundle/bundle_query.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numbers>
#include <type_traits>

#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/bundle_test_support.h"
#include "framework/bundle/edge_placement.h"
#include "framework/core/random.h"
#include "framework/core/angles.h"
#include "framework/core/input_error.h"

namespace bboe {
namespace {

// A state anywhere in a 20 m box (a cube for a spatial system), its other components within bounds.
State randomState(const System& system, SplitMix64& rng) {
  for (;;) {
    State x(system.stateDim());
    x[0] = rng.uniform(-10.0, 10.0);
    x[1] = rng.uniform(-10.0, 10.0);
    for (int c = 2; c < system.stateDim(); ++c) {
      const bool unbounded = system.spatial() && c == 2;  // z: the world bounds it
      x[c] = unbounded ? rng.uniform(-10.0, 10.0) : rng.uniform(system.stateBounds().lower[c], system.stateBounds().upper[c]);
    }
    if (system.stateInBounds(x)) return x;
  }
}

class BundleQueryTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::shared_ptr<const System> system_ = testing::builtinSystem(GetParam());
  EdgeBundle bundle_ = generateBundle(*system_, {2000, 17});
  BundleQuery query_{bundle_, *system_};
  BundleQueryWorkspace ws_;
};

TEST_P(BundleQueryTest, NearEdgesMatchABruteForceScan) {
  SplitMix64 rng(5);
  const int k = system_->nonPoseDim();
  for (EdgeDirection direction : {EdgeDirection::kForward, EdgeDirection::kBackward}) {
    for (double theta : {0.05, 0.2, 1.0}) {
      for (int trial = 0; trial < 20; ++trial) {
        const State x = randomState(*system_, rng);
        std::array<double, kMaxStateDim> mine{}, theirs{};
        system_->nonPoseCoordinates(x, mine.data());
        std::vector<std::uint32_t> expected;
        for (std::size_t i = 0; i < bundle_.size(); ++i) {
          const State edge_state =
              direction == EdgeDirection::kForward ? bundle_.startState(i) : bundle_.endState(i);
          system_->nonPoseCoordinates(edge_state, theirs.data());
          double squared = 0.0;
          for (int c = 0; c < k; ++c) squared += (mine[c] - theirs[c]) * (mine[c] - theirs[c]);
          if (squared < theta * theta) expected.push_back(static_cast<std::uint32_t>(i));
        }
        query_.nearEdges(x, theta, direction, ws_);
        EXPECT_EQ(ws_.near, expected) << "theta " << theta << " trial " << trial;
      }
    }
  }
}

TEST_P(BundleQueryTest, RankedDistancesAreThoseOfThePlacedEdges) {
  SplitMix64 rng(8);
  for (int trial = 0; trial < 10; ++trial) {
    const State x = randomState(*system_, rng);
    const State target = randomState(*system_, rng);
    for (EdgeDirection direction : {EdgeDirection::kForward, EdgeDirection::kBackward}) {
      RankedEdges& ranked = query_.rankNearEdges(x, target, 0.3, direction, ws_);
      ASSERT_FALSE(ranked.empty());
      for (std::size_t j = 0; j < ranked.size(); ++j) {
        const RankedCandidate& candidate = ranked.at(j);
        const State placed = direction == EdgeDirection::kForward
                                 ? placedEnd(*system_, bundle_, candidate.edge, x)
                                 : placedStartBackward(*system_, bundle_, candidate.edge, x);
        const double expected = std::pow(system_->distance(placed, target), 2);
        ASSERT_NEAR(candidate.squared_distance, expected, 1e-9 * (1.0 + expected)) << "edge " << candidate.edge;
      }
      // The best edge is no farther than any other.
      const double best = ranked.rank(0).squared_distance;
      for (std::size_t j = 0; j < ranked.size(); ++j) EXPECT_LE(best, ranked.at(j).squared_distance);
    }
  }
}


// The comparator every ranking must reproduce: distance rounded to float, then edge index.
std::vector<RankedCandidate> bruteForceRanking(const BundleQuery& query, const BundleQueryWorkspace& ws) {
  std::vector<RankedCandidate> all;
  for (std::size_t i = 0; i < query.candidateCount(ws); ++i) all.push_back(query.at(i, ws));
  std::sort(all.begin(), all.end(), [](const RankedCandidate& a, const RankedCandidate& b) {
    const float fa = static_cast<float>(a.squared_distance), fb = static_cast<float>(b.squared_distance);
    return fa < fb || (fa == fb && a.edge < b.edge);
  });
  return all;
}

// Every edge twice (edges i and i + n identical): every distance is a tie.
EdgeBundle duplicated(const System& system, const EdgeBundle& bundle) {
  const BundleColumns& c = bundle.columns();
  const std::size_t n = c.edge_count;
  BundleColumns d;
  d.edge_count = 2 * n;
  const auto twice = [n](const auto& column) {
    std::remove_cvref_t<decltype(column)> out;
    for (std::size_t start = 0; start < column.size(); start += n) {
      for (int copy = 0; copy < 2; ++copy) out.insert(out.end(), column.begin() + start, column.begin() + start + n);
    }
    return out;
  };
  d.start_free = twice(c.start_free);
  d.end = twice(c.end);
  d.control = twice(c.control);
  d.steps = twice(c.steps);
  d.trajectory = c.trajectory;
  d.trajectory.insert(d.trajectory.end(), c.trajectory.begin(), c.trajectory.end());
  return EdgeBundle(system, std::move(d));
}

TEST_P(BundleQueryTest, LazyRanksEqualABruteForceSortWithTheSameComparator) {
  const EdgeBundle tied = duplicated(*system_, bundle_);
  SplitMix64 rng(23);
  for (const EdgeBundle* bundle : {static_cast<const EdgeBundle*>(&bundle_), &tied}) {
    const BundleQuery query(*bundle, *system_);
    BundleQueryWorkspace ws;
    for (int trial = 0; trial < 40; ++trial) {
      const State x = randomState(*system_, rng);
      State target = trial % 4 == 0 ? x : randomState(*system_, rng);
      // Targets straddling the yaw wrap, seen from the node, and targets on the node itself.
      if (trial % 4 == 1) target[2] = wrapAngle(x[2] + std::numbers::pi - 1e-9);
      if (trial % 4 == 2) target[2] = wrapAngle(x[2] - std::numbers::pi + 1e-9);
      // Every third trial leaves out edges (as skip_tried does), among them likely rank 0.
      std::vector<std::uint32_t> excluded;
      if (trial % 3 == 0) {
        query.beginRanking(x, target, 0.1, EdgeDirection::kForward, ws);
        if (query.candidateCount(ws) > 0) excluded.push_back(query.rank(0, ws).edge);
        for (int j = 0; j < 12; ++j) excluded.push_back(static_cast<std::uint32_t>(rng.uniformInt(0, static_cast<int>(bundle->size()) - 1)));
        std::sort(excluded.begin(), excluded.end());
        excluded.erase(std::unique(excluded.begin(), excluded.end()), excluded.end());
      }
      for (EdgeDirection direction : {EdgeDirection::kForward, EdgeDirection::kBackward}) {
        query.beginRanking(x, target, 0.1, direction, ws, &excluded);
        const std::vector<RankedCandidate> expected = bruteForceRanking(query, ws);
        for (const RankedCandidate& c : expected) ASSERT_FALSE(std::binary_search(excluded.begin(), excluded.end(), c.edge));
        if (expected.empty()) continue;
        // Rank 0 alone (the index path for pose-only systems), then strided ranks on demand,
        // in even trials with the stride announced as beta_biased announces it.
        EXPECT_EQ(query.rank(0, ws), expected[0]) << "trial " << trial;
        const std::size_t stride = 1 + expected.size() / 20;
        const std::size_t announced = trial % 2 == 0 ? stride : 0;
        for (std::size_t k = stride; k < expected.size(); k += stride) {
          ASSERT_EQ(query.rank(k, ws, announced), expected[k]) << "rank " << k;
        }
        // Ranks asked in any order, again from a fresh ranking.
        query.beginRanking(x, target, 0.1, direction, ws, &excluded);
        for (std::size_t k : {expected.size() - 1, expected.size() / 2, std::size_t{1}, std::size_t{0}, expected.size() / 3}) {
          if (k < expected.size()) {
            ASSERT_EQ(query.rank(k, ws), expected[k]) << "rank " << k;
          }
        }
      }
    }
  }
}

// A known beta_near (the extenders keep each tree node's) ranks exactly as a fresh query does,
// with and without excluded edges.
TEST_P(BundleQueryTest, AKnownNearSetRanksAsTheIndexQueryDoes) {
  SplitMix64 rng(31);
  BundleQueryWorkspace fresh, known;
  for (int trial = 0; trial < 30; ++trial) {
    const State x = randomState(*system_, rng);
    const State target = randomState(*system_, rng);
    for (EdgeDirection direction : {EdgeDirection::kForward, EdgeDirection::kBackward}) {
      query_.nearEdges(x, 0.2, direction, known);
      const std::vector<std::uint32_t> near = known.near;
      std::vector<std::uint32_t> excluded;
      if (trial % 2 == 1 && !near.empty()) excluded.push_back(near[near.size() / 2]);
      query_.beginRanking(x, target, 0.2, direction, fresh, &excluded);
      query_.beginRanking(x, target, 0.2, direction, known, &excluded, &near);
      ASSERT_EQ(query_.candidateCount(known), query_.candidateCount(fresh)) << "trial " << trial;
      for (std::size_t k = 0; k < query_.candidateCount(fresh); ++k) {
        ASSERT_EQ(query_.rank(k, known), query_.rank(k, fresh)) << "trial " << trial << " rank " << k;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Systems, BundleQueryTest, ::testing::ValuesIn(testing::builtinSystemNames()));

TEST(BundleQueryDiffDrive, EveryEdgeIsNearEveryState) {
  const auto system = testing::builtinSystem("diff_drive");
  const EdgeBundle bundle = generateBundle(*system, {100, 1});
  const BundleQuery query(bundle, *system);
  BundleQueryWorkspace ws;
  query.nearEdges(State::Zero(3), 0.0, EdgeDirection::kForward, ws);
  EXPECT_EQ(ws.near.size(), 100u);
  EXPECT_EQ(query.rankNearEdges(State::Zero(3), State::Ones(3), 0.0, EdgeDirection::kForward, ws).size(), 100u);
}

TEST(BundleQueryIdentity, RefusesAnotherSystem) {
  const auto unicycle = testing::builtinSystem("unicycle");
  const auto diff_drive = testing::builtinSystem("diff_drive");
  const EdgeBundle bundle = generateBundle(*unicycle, {10, 1});
  EXPECT_THROW(BundleQuery(bundle, *diff_drive), InputError);
}

}  // namespace
}  // namespace bboe
