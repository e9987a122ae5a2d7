#include "framework/bundle/bundle_generator.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "framework/bundle/bundle_file.h"
#include "framework/bundle/bundle_test_support.h"
#include "framework/core/angles.h"
#include "framework/core/input_error.h"

namespace bboe {
namespace {

class BundleGeneratorTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::shared_ptr<const System> system_ = testing::builtinSystem(GetParam());
};

TEST_P(BundleGeneratorTest, IsBitIdenticalWhateverTheThreadCount) {
  const BundleGenerationOptions options{3000, 42};
  std::string reference;
  for (int threads : {1, 2, 4}) {
    tbb::task_arena arena(threads);
    const std::string bytes = arena.execute([&] {
      return serializeBundle(bundleIdentityOf(*system_), generateBundleColumns(*system_, options));
    });
    if (reference.empty()) reference = bytes;
    EXPECT_EQ(bytes, reference) << threads << " threads";
  }
}

TEST_P(BundleGeneratorTest, SeedsGiveDifferentBundles) {
  const BundleColumns a = generateBundleColumns(*system_, {200, 1});
  const BundleColumns b = generateBundleColumns(*system_, {200, 2});
  EXPECT_NE(a.end, b.end);
}

// The official bundles' starts (issue 26, row G): a share of each speed exactly at a bound.
TEST(BundleGeneratorExtremes, PutsTheGivenShareOfStartsAtTheBounds) {
  const auto system = testing::builtinSystem("treaded_vehicle");
  BundleGenerationOptions options{4000, 5};
  options.extreme_fractions = {0.3, 0.0};
  const EdgeBundle bundle = generateBundle(*system, options);
  const StateBounds& bounds = system->stateBounds();
  int at_bound[2] = {0, 0};
  int lower = 0;
  for (std::size_t i = 0; i < bundle.size(); ++i) {
    const State x = bundle.startState(i);
    for (int c = 0; c < 2; ++c) {
      const bool low = x[3 + c] == bounds.lower[3 + c];
      at_bound[c] += low || x[3 + c] == bounds.upper[3 + c] ? 1 : 0;
      lower += c == 0 && low ? 1 : 0;
    }
  }
  // 30 % of 4000 starts drawn at a bound; a few resampled away when their motion left the bounds.
  EXPECT_GT(at_bound[0], 1000);
  EXPECT_LT(at_bound[0], 1400);
  EXPECT_GT(lower, at_bound[0] / 3);  // both bounds, at even odds
  EXPECT_LT(lower, at_bound[0] * 2 / 3);
  EXPECT_EQ(at_bound[1], 0);
  // Without the option the draws are those of before it existed: no start at a bound.
  const EdgeBundle uniform = generateBundle(*system, {4000, 5});
  int uniform_at_bound = 0;
  for (std::size_t i = 0; i < uniform.size(); ++i) {
    const State x = uniform.startState(i);
    uniform_at_bound += x[3] == bounds.lower[3] || x[3] == bounds.upper[3] ? 1 : 0;
  }
  EXPECT_EQ(uniform_at_bound, 0);
  options.extreme_fractions = {0.1};
  EXPECT_THROW(generateBundle(*system, options), InputError);
}

TEST_P(BundleGeneratorTest, EdgesAreTheIntegratedMotionOfTheirControl) {
  const EdgeBundle bundle = generateBundle(*system_, {500, 7});
  ASSERT_EQ(bundle.size(), 500u);
  const int dim = system_->stateDim();
  for (std::size_t i = 0; i < bundle.size(); ++i) {
    State x = bundle.startState(i);
    EXPECT_EQ(x.head(3), State::Zero(3)) << "edge " << i;
    EXPECT_TRUE(system_->stateInBounds(x)) << "edge " << i;
    EXPECT_TRUE(system_->controlInBounds(bundle.control(i))) << "edge " << i;
    EXPECT_GE(bundle.steps(i), system_->minEdgeSteps());
    EXPECT_LE(bundle.steps(i), system_->maxEdgeSteps());
    const auto trajectory = bundle.trajectory(i);
    ASSERT_EQ(trajectory.size(), static_cast<std::size_t>(bundle.steps(i) * dim));
    for (int k = 0; k < bundle.steps(i); ++k) {
      x = system_->step(x, bundle.control(i));
      ASSERT_TRUE(system_->stateInBounds(x)) << "edge " << i << " step " << k;
      for (int c = 0; c < dim; ++c) EXPECT_EQ(trajectory[k * dim + c], static_cast<float>(x[c]));
    }
    EXPECT_EQ(x, bundle.endState(i)) << "edge " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Systems, BundleGeneratorTest, ::testing::ValuesIn(testing::builtinSystemNames()));

TEST(BundleGeneratorCarWithTrailer, SamplesTheHitchAngleWithTheCarAtYawZero) {
  const auto system = testing::builtinSystem("car_with_trailer");
  const EdgeBundle bundle = generateBundle(*system, {2000, 3});
  double smallest = 0.0;
  double largest = 0.0;
  for (std::size_t i = 0; i < bundle.size(); ++i) {
    const State start = bundle.startState(i);
    double hitch = 0.0;
    system->nonPoseCoordinates(start, &hitch);
    EXPECT_DOUBLE_EQ(hitch, -start[3]);  // yaw1 = -hitch when yaw0 = 0
    smallest = std::min(smallest, hitch);
    largest = std::max(largest, hitch);
  }
  // Both signs of the jackknife range (pi/4 in the default model) are covered.
  EXPECT_LT(smallest, -0.7);
  EXPECT_GT(largest, 0.7);
}

}  // namespace
}  // namespace bboe

namespace bboe {
namespace {

// A maneuver library: every grid combination once, in order (the first control slowest), then
// again from the start when more edges are asked for; each edge still integrates its control.
TEST(BundleGeneratorControlGrid, EdgesCycleThroughTheCombinationsInOrder) {
  const std::shared_ptr<const System> system = testing::builtinSystem("official_unicycle");
  const std::vector<std::vector<double>> grid = {{-2.0, 3.0}, {-0.5, 0.0, 1.0}};
  EXPECT_EQ(actionCount(grid), 6u);
  const EdgeBundle bundle = generateBundle(*system, {8, 3, grid});
  ASSERT_EQ(bundle.size(), 8u);
  const double expected[8][2] = {{-2, -0.5}, {-2, 0}, {-2, 1}, {3, -0.5}, {3, 0}, {3, 1}, {-2, -0.5}, {-2, 0}};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(bundle.control(i)[0], expected[i][0]) << "edge " << i;
    EXPECT_EQ(bundle.control(i)[1], expected[i][1]) << "edge " << i;
    State x = bundle.startState(i);
    for (int k = 0; k < bundle.steps(i); ++k) x = system->step(x, bundle.control(i));
    EXPECT_EQ(x, bundle.endState(i));
  }
}

// The official 1 000-edge library: the 190 actions for random durations of 1 to 10 steps,
// whatever the model's own edge durations (1 s for official_unicycle).
TEST(BundleGeneratorControlGrid, DurationsMayDifferFromTheModels) {
  const std::shared_ptr<const System> system = testing::builtinSystem("official_unicycle");
  BundleGenerationOptions options{1000, 42, system->actionGrid()};
  options.min_steps = 1;
  options.max_steps = 10;
  const EdgeBundle bundle = generateBundle(*system, options);
  int shortest = 100, longest = 0;
  for (std::size_t i = 0; i < bundle.size(); ++i) {
    shortest = std::min(shortest, bundle.steps(i));
    longest = std::max(longest, bundle.steps(i));
    EXPECT_EQ(bundle.control(i), actionOf(system->actionGrid(), i)) << "edge " << i;
  }
  EXPECT_EQ(shortest, 1);
  EXPECT_EQ(longest, 10);
  options.min_steps = 0;
  options.max_steps = 3;
  EXPECT_THROW(generateBundle(*system, options), InputError);
}

TEST(BundleGeneratorControlGrid, GridsThatDoNotFitTheSystemAreRefused) {
  const std::shared_ptr<const System> system = testing::builtinSystem("official_unicycle");
  for (const ActionGrid& grid : {ActionGrid{{1.0}}, ActionGrid{{1.0}, {}}, ActionGrid{{6.0}, {0.0}}, ActionGrid{{1.0}, {std::nan("")}}}) {
    EXPECT_THROW(generateBundle(*system, {4, 1, grid}), InputError);  // one list for two; empty; |v| > 5; NaN
  }
}

}  // namespace
}  // namespace bboe
