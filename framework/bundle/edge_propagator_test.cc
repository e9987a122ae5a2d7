#include "framework/bundle/edge_propagator.h"

#include <gtest/gtest.h>

#include "framework/bundle/bundle_generator.h"
#include "framework/bundle/bundle_test_support.h"
#include "framework/bundle/edge_placement.h"
#include "framework/core/random.h"

namespace bboe {
namespace {

constexpr double kExact = 1e-9;

// z moves only spatial systems, yaw only planar ones.
Pose randomPose(SplitMix64& rng) {
  Pose pose{rng.uniform(-9.0, 9.0), rng.uniform(-9.0, 9.0), rng.uniform(-3.0, 3.0)};
  pose.z = rng.uniform(-1.0, 1.0);
  return pose;
}

class EdgePropagatorTest : public ::testing::TestWithParam<std::string> {
 protected:
  // A tree state at `pose` whose non-pose part is edge i's own start: the placed edge is then
  // the true motion for every system.
  State matchingState(std::size_t i, const Pose& pose) const { return system_->transform(bundle_.startState(i), pose); }
  std::size_t randomEdge(SplitMix64& rng) const {
    return static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(bundle_.size()) - 1));
  }

  std::shared_ptr<const System> system_ = testing::builtinSystem(GetParam());
  EdgeBundle bundle_ = generateBundle(*system_, {1000, 23});
  World open_world_ = testing::openWorldFor(*system_);
  ValidityWorkspace ws_;
};

TEST_P(EdgePropagatorTest, ForwardPlacementMatchesReintegration) {
  const EdgePropagator propagator(*system_, bundle_, open_world_);
  const double position_bound = floatTrajectoryMargin(*system_, bundle_.maxTrajectoryPositionMagnitude());
  SplitMix64 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t i = randomEdge(rng);
    const Pose pose = randomPose(rng);
    const State x = matchingState(i, pose);
    State reintegrated = x;
    for (int k = 0; k < bundle_.steps(i); ++k) {
      reintegrated = system_->step(reintegrated, bundle_.control(i));
      const State from_float = placedTrajectoryState(*system_, bundle_, i, k, pose);
      ASSERT_LE(system_->positionDistance(from_float, reintegrated), position_bound) << "edge " << i << " step " << k;
    }
    EXPECT_LT(system_->distance(placedEnd(*system_, bundle_, i, x), reintegrated), kExact) << "edge " << i;
    const EdgeMotion motion = propagator.propagate(i, x, ws_);
    ASSERT_TRUE(motion.success());
    EXPECT_LT(system_->distance(motion.state, reintegrated), kExact);
  }
}

TEST_P(EdgePropagatorTest, BackwardPlacementEndsAtTheGivenState) {
  SplitMix64 rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t i = randomEdge(rng);
    const State g = system_->transform(bundle_.endState(i), randomPose(rng));
    State x = placedStartBackward(*system_, bundle_, i, g);
    const Pose start_pose = backwardStartPose(*system_, bundle_, i, g);
    EXPECT_LT(system_->distance(x, system_->transform(bundle_.startState(i), start_pose)), kExact);
    for (int k = 0; k < bundle_.steps(i); ++k) x = system_->step(x, bundle_.control(i));
    EXPECT_LT(system_->distance(x, g), kExact) << "edge " << i;
  }
}

TEST_P(EdgePropagatorTest, FloatCheckIsNeverMorePermissiveThanReintegration) {
  const World world = testing::clutteredWorldFor(*system_, 150, 99);
  const EdgePropagator propagator(*system_, bundle_, world);
  SplitMix64 rng(3);
  int agreements = 0;
  int placements = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t i = randomEdge(rng);
    const Pose pose = randomPose(rng);
    const State x = matchingState(i, pose);
    if (!propagator.exactChecker().isValid(x, ws_)) continue;
    ++placements;
    const int float_steps = propagator.checkPlaced(i, x, pose, ws_);
    const EdgeMotion exact = propagator.propagate(i, x, ws_);
    ASSERT_LE(float_steps, exact.valid_steps) << "edge " << i;
    agreements += float_steps == exact.valid_steps;
    if (!exact.success()) {
      // The report names the first invalid step: the state before it is valid, the sweep into
      // the next one is not.
      const Control u = bundle_.control(i);
      SweptMotion replay(propagator.exactChecker(), x, u, exact.steps * system_->dt(), ws_);
      State reintegrated = x;
      for (int k = 0; k < exact.valid_steps; ++k) {
        reintegrated = system_->step(reintegrated, u);
        ASSERT_TRUE(replay.stepTo(reintegrated));
      }
      EXPECT_EQ(exact.state, reintegrated);
      EXPECT_FALSE(replay.stepTo(system_->step(reintegrated, u)));
    }
  }
  // The margin is a few micrometres: it should almost never change the verdict. (The official
  // models' 0.4 m discs fit into fewer places of this world than the 0.5 m boxes.)
  EXPECT_GT(placements, 1000);
  EXPECT_GE(agreements, placements * 99 / 100);
}

INSTANTIATE_TEST_SUITE_P(Systems, EdgePropagatorTest, ::testing::ValuesIn(testing::builtinSystemNames()));

TEST(EdgePropagatorDiffDrive, ExtendUsesThePlacedEdgeAndItsExactEnd) {
  const auto system = testing::builtinSystem("diff_drive");
  const EdgeBundle bundle = generateBundle(*system, {500, 4});
  const World world = testing::clutteredWorld(100, 5);
  const EdgePropagator propagator(*system, bundle, world);
  ValidityWorkspace ws;
  SplitMix64 rng(6);
  int successes = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const auto i = static_cast<std::size_t>(rng.uniformInt(0, 499));
    const State x = system->transform(State::Zero(3), randomPose(rng));
    if (!propagator.exactChecker().isValid(x, ws)) continue;
    const EdgeMotion motion = propagator.extend(i, x, ws);
    EXPECT_EQ(motion.valid_steps, propagator.checkPlaced(i, x, system->poseOf(x), ws));
    if (!motion.success()) continue;
    ++successes;
    EXPECT_EQ(motion.state, placedEnd(*system, bundle, i, x));
    EXPECT_TRUE(propagator.propagate(i, x, ws).success());
  }
  EXPECT_GT(successes, 100);
}

TEST(EdgePropagatorBackward, ChecksThePlacedStartAndTrajectory) {
  const auto system = testing::builtinSystem("unicycle");
  const EdgeBundle bundle = generateBundle(*system, {300, 8});
  const World world = testing::clutteredWorld(100, 5);
  const EdgePropagator propagator(*system, bundle, world);
  ValidityWorkspace ws;
  SplitMix64 rng(9);
  for (int trial = 0; trial < 500; ++trial) {
    const auto i = static_cast<std::size_t>(rng.uniformInt(0, 299));
    const State g = system->transform(bundle.endState(i), randomPose(rng));
    const EdgeMotion motion = propagator.extendBackward(i, g, ws);
    EXPECT_LT(system->distance(motion.state, placedStartBackward(*system, bundle, i, g)), kExact);
    if (!motion.success()) continue;
    // A successful backward edge is valid when re-integrated forward from its start.
    EXPECT_TRUE(propagator.propagate(i, motion.state, ws).success()) << "edge " << i;
  }
}

// The official code's reverse tree: the edge's control integrated backward from a node whose
// speeds need not be the edge's. Its start, integrated forward again, comes back to the node
// (RK4 is not exactly reversible: to 1e-6 over an edge), every state on the way is checked
// exactly, and a collision stops it.
TEST(EdgePropagatorBackward, IntegratesTheControlBackwardFromAnyNode) {
  const auto system = testing::builtinSystem("unicycle");
  const EdgeBundle bundle = generateBundle(*system, {300, 8});
  const World world = testing::clutteredWorld(100, 5);
  const EdgePropagator propagator(*system, bundle, world);
  const StateValidityChecker exact(*system, world);
  ValidityWorkspace ws;
  SplitMix64 rng(4);
  int successes = 0, failures = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const auto i = static_cast<std::size_t>(rng.uniformInt(0, 299));
    State g = system->transform(bundle.endState(i), randomPose(rng));
    for (int c = kPoseDim; c < g.size(); ++c) g[c] += rng.uniform(-0.05, 0.05);  // not the edge's own speeds
    const EdgeMotion motion = propagator.integrateBackward(i, g, ws);
    State x = motion.state;
    for (int k = 0; k < motion.valid_steps; ++k) {
      ASSERT_TRUE(exact.isValid(x, ws)) << "edge " << i << " step " << k;
      x = system->step(x, bundle.control(i));
    }
    if (!motion.success()) {
      ++failures;
      continue;
    }
    ++successes;
    EXPECT_LT(system->distance(x, g), 1e-6) << "edge " << i;
    EXPECT_GT(system->distance(motion.state, placedStartBackward(*system, bundle, i, g)), 0.0) << "edge " << i;
  }
  EXPECT_GT(successes, 50);
  EXPECT_GT(failures, 50);
}

}  // namespace
}  // namespace bboe
