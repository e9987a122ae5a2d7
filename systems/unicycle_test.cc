#include "systems/unicycle.h"

#include <cmath>

#include <gtest/gtest.h>

#include "systems/system_registry.h"
#include "systems/system_test_support.h"

namespace bboe {
namespace {

using testing::arcErrorBound;
using testing::expectStatesNear;
using testing::integrate;
using testing::makeControl;
using testing::makeState;

class UnicycleTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault("unicycle");
};

TEST_F(UnicycleTest, DefaultModelMatchesDynobenchUnicycle2) {
  EXPECT_EQ(system_->stateDim(), 5);
  EXPECT_EQ(system_->controlDim(), 2);
  EXPECT_EQ(system_->maxEdgeSteps(), 30);
  EXPECT_EQ(system_->controlBounds().upper, makeControl({0.25, 0.25}));
  EXPECT_DOUBLE_EQ(system_->stateBounds().upper[3], 0.5);
  EXPECT_DOUBLE_EQ(system_->stateBounds().lower[4], -0.5);
  EXPECT_EQ(system_->distanceWeights(), makeState({1.0, 1.0, 0.5, 0.25, 0.25}));
}

TEST_F(UnicycleTest, ZeroAccelerationDrivesAConstantVelocityArc) {
  const double v = 0.4;
  const double w = -0.3;
  const int steps = 20;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({0.0, 0.0, 0.0, v, w}), makeControl({0.0, 0.0}), steps);
  const double r = v / w;
  expectStatesNear(*system_, end, makeState({r * std::sin(w * t), r * (1.0 - std::cos(w * t)), w * t, v, w}),
                   arcErrorBound(t, system_->dt(), v, w));
}

TEST_F(UnicycleTest, ConstantAccelerationAlongTheHeadingIsUniformlyAccelerated) {
  const double v0 = 0.1;
  const double a = 0.2;
  const int steps = 15;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({0.0, 0.0, 0.0, v0, 0.0}), makeControl({a, 0.0}), steps);
  // x is quadratic in t, which RK4 integrates exactly.
  expectStatesNear(*system_, end, makeState({v0 * t + 0.5 * a * t * t, 0.0, 0.0, v0 + a * t, 0.0}), 1e-12);
}

TEST_F(UnicycleTest, VelocitiesAreTheNonPoseCoordinatesAndAreBounded) {
  const State x = makeState({3.0, 4.0, 1.0, 0.2, -0.1});
  ASSERT_EQ(system_->nonPoseDim(), 2);
  double non_pose[2];
  system_->nonPoseCoordinates(x, non_pose);
  EXPECT_EQ(non_pose[0], 0.2);
  EXPECT_EQ(non_pose[1], -0.1);
  EXPECT_TRUE(system_->stateInBounds(x));
  EXPECT_FALSE(system_->stateInBounds(makeState({3.0, 4.0, 1.0, 0.6, 0.0})));
  EXPECT_FALSE(system_->stateInBounds(makeState({3.0, 4.0, 1.0, 0.0, -0.6})));
}

}  // namespace
}  // namespace bboe
