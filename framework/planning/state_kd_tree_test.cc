#include "framework/planning/state_kd_tree.h"

#include <gtest/gtest.h>

#include <random>

#include "systems/system_registry.h"

namespace bboe {
namespace {

State randomState(const System& system, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  State x(system.stateDim());
  x[0] = 10.0 * u(rng);
  x[1] = 10.0 * u(rng);
  for (int i = 2; i < system.stateDim(); ++i) {
    const double lo = std::max(system.stateBounds().lower[i], -3.14159);
    const double hi = std::min(system.stateBounds().upper[i], 3.14159);
    x[i] = lo + (hi - lo) * u(rng);
  }
  return x;
}

// The index must agree with a brute-force scan under System::distance, wrap-around included.
class StateKdTreeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(StateKdTreeTest, MatchesBruteForce) {
  const auto system = systemRegistry().makeDefault(GetParam());
  std::mt19937_64 rng(7);
  StateKdTree tree(*system);
  std::vector<State> states;
  for (int i = 0; i < 2000; ++i) {
    states.push_back(randomState(*system, rng));
    tree.add(states.back());
  }
  std::vector<int> hits;
  for (int q = 0; q < 300; ++q) {
    const State x = randomState(*system, rng);
    int best = 0;
    for (int i = 1; i < static_cast<int>(states.size()); ++i)
      if (system->distance(states[i], x) < system->distance(states[best], x)) best = i;
    const int found = tree.nearest(x);
    EXPECT_NEAR(system->distance(states[found], x), system->distance(states[best], x), 1e-12);

    const double radius = 0.8;
    tree.withinRadius(x, radius, hits);
    std::vector<int> expected;
    for (int i = 0; i < static_cast<int>(states.size()); ++i)
      if (system->distance(states[i], x) <= radius) expected.push_back(i);
    EXPECT_EQ(hits, expected);
  }
}

TEST_P(StateKdTreeTest, FindsNeighbourAcrossTheYawWrap) {
  const auto system = systemRegistry().makeDefault(GetParam());
  if (system->spatial()) GTEST_SKIP() << GetParam() << ": a spatial system has no yaw";
  if (system->distanceWeights()[2] == 0.0) GTEST_SKIP() << GetParam() << ": yaw does not count in its distance (the official models)";
  StateKdTree tree(*system);
  State a = State::Zero(system->stateDim());
  a[2] = 3.1;
  State far = a;
  far[2] = 0.0;
  tree.add(far);
  tree.add(a);
  State q = a;
  q[2] = -3.1;  // 0.083 rad from a across the wrap, 3.1 rad from far
  EXPECT_EQ(tree.nearest(q), 1);
  std::vector<int> hits;
  tree.withinRadius(q, 0.1, hits);
  EXPECT_EQ(hits, std::vector<int>{1});
}

INSTANTIATE_TEST_SUITE_P(AllSystems, StateKdTreeTest, ::testing::ValuesIn(systemRegistry().names()));

}  // namespace
}  // namespace bboe
