#include "systems/quadrotor_6d.h"

#include <gtest/gtest.h>

#include "systems/system_registry.h"
#include "systems/system_test_support.h"

namespace bboe {
namespace {

using testing::expectStatesNear;
using testing::integrate;
using testing::makeControl;
using testing::makeState;

class Quadrotor6DTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault("quadrotor_6d");
};

TEST_F(Quadrotor6DTest, ModelIsTheOfficialQuadrotor) {
  EXPECT_TRUE(system_->spatial());
  EXPECT_EQ(system_->stateDim(), 6);
  EXPECT_EQ(system_->controlBounds().upper, makeControl({2.0, 2.0, 2.0}));
  EXPECT_EQ(system_->stateBounds().upper.tail<3>(), makeState({0.5, 0.5, 0.5}));
  EXPECT_EQ(system_->distanceWeights(), makeState({1, 1, 1, 1, 1, 1}));
  EXPECT_TRUE(system_->angleIndices().empty());
  EXPECT_EQ(system_->description().bundle_edges, 100000u);
}

// Below the speed bound a constant acceleration is integrated exactly by RK4.
TEST_F(Quadrotor6DTest, ConstantAccelerationBelowTheSpeedBoundIsExact) {
  const State x0 = makeState({1, 2, 3, 0.1, -0.2, 0.0});
  const Control u = makeControl({0.5, 0.25, -0.5});
  const int steps = 5;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, x0, u, steps);
  State expected = x0;
  for (int i = 0; i < 3; ++i) {
    expected[i] = x0[i] + x0[3 + i] * t + 0.5 * u[i] * t * t;
    expected[3 + i] = x0[3 + i] + u[i] * t;
  }
  expectStatesNear(*system_, end, expected, 1e-12);
}

// Each component saturates on its own (a per-axis box, not a norm), and the saturated speed is
// what moves the position.
TEST_F(Quadrotor6DTest, EachVelocityComponentSaturatesOnItsOwn) {
  const State end = integrate(*system_, makeState({0, 0, 0, 0.5, -0.5, 0.0}), makeControl({2, -2, 0}), 10);
  EXPECT_EQ(end[3], 0.5);
  EXPECT_EQ(end[4], -0.5);
  EXPECT_EQ(end[5], 0.0);
  EXPECT_NEAR(end[0], 0.5, 1e-12);
  EXPECT_NEAR(end[1], -0.5, 1e-12);
}

TEST_F(Quadrotor6DTest, EdgesArePlacedByTranslationOnly) {
  const State local = makeState({1, -2, 0.5, 0.3, 0.1, -0.4});
  const Pose pose{.x = 10, .y = 20, .yaw = 1.0, .z = 4};
  const State world = system_->transform(local, pose);
  expectStatesNear(*system_, world, makeState({11, 18, 4.5, 0.3, 0.1, -0.4}), 0.0);
  expectStatesNear(*system_, system_->inverseTransform(world, pose), local, 1e-15);
  const Pose of = system_->poseOf(world);
  EXPECT_EQ(of.z, 4.5);
  EXPECT_EQ(of.yaw, 0.0);
  EXPECT_DOUBLE_EQ(system_->positionDistance(makeState({0, 0, 0, 0, 0, 0}), makeState({2, 3, 6, 0, 0, 0})), 7.0);
}

TEST_F(Quadrotor6DTest, FootprintIsOneSphere) {
  Footprint footprint;
  system_->footprint(makeState({1, 2, 3, 0, 0, 0}), footprint, 0.05);
  ASSERT_EQ(footprint.spheres.size(), 1u);
  EXPECT_TRUE(footprint.bodies.empty());
  EXPECT_EQ(footprint.spheres[0].center.z, 3.0);
  EXPECT_DOUBLE_EQ(footprint.spheres[0].radius, 0.3);
  double near[3];
  system_->nonPoseCoordinates(makeState({1, 2, 3, 0.1, 0.2, 0.3}), near);
  EXPECT_EQ(near[2], 0.3);
}

}  // namespace
}  // namespace bboe
