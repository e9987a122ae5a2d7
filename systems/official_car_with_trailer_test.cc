#include "systems/official_car_with_trailer.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "systems/system_registry.h"
#include "systems/system_test_support.h"

namespace bboe {
namespace {

using testing::expectStatesNear;
using testing::integrate;
using testing::makeControl;
using testing::makeState;

class OfficialCarWithTrailerTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault("official_car_with_trailer");
};

TEST_F(OfficialCarWithTrailerTest, ModelIsTheOfficialCar) {
  EXPECT_EQ(system_->stateDim(), 6);
  EXPECT_EQ(system_->controlBounds().upper, makeControl({4.0, 2.0}));
  EXPECT_DOUBLE_EQ(system_->stateBounds().upper[3], 4.0);
  EXPECT_DOUBLE_EQ(system_->stateBounds().upper[4], std::numbers::pi / 3);
  EXPECT_EQ(system_->distanceWeights(), makeState({1, 1, 0, 0.25, 0, 0}));
  EXPECT_EQ(system_->description().bundle_edges, 50000u);
  EXPECT_NEAR(system_->boundingRadius(), 0.4 / std::cos(std::numbers::pi / 16), 1e-8);
}

// Constant acceleration from rest, straight: x = a t^2 / 2, v = a t, and the trailer, aligned,
// stays aligned (RK4 integrates the quadratic exactly).
TEST_F(OfficialCarWithTrailerTest, StraightAccelerationIsAParabolaAndKeepsTheTrailerAligned) {
  const double a = 1.5;
  const int steps = 20;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({1, 2, 0, 0, 0, 0}), makeControl({a, 0}), steps);
  expectStatesNear(*system_, end, makeState({1 + 0.5 * a * t * t, 2, 0, a * t, 0, 0}), 1e-12);
}

// At constant speed v and steering s the car turns at v sin(s) on a circle of radius
// cos(s) / sin(s), and the trailer angle relaxes as tan((yaw - yaw1) / 2) ~ exp(-v t) when
// the car drives straight.
TEST_F(OfficialCarWithTrailerTest, ConstantSteeringDrivesACircleAndTheTrailerFollowsAStraightCar) {
  const double v = 2.0, s = 0.3;
  const int steps = 10;
  const double t = steps * system_->dt();
  const State arc = integrate(*system_, makeState({0, 0, 0, v, s, 0}), makeControl({0, 0}), steps);
  const double w = v * std::sin(s), r = v * std::cos(s) / w;
  EXPECT_NEAR(arc[0], r * std::sin(w * t), 1e-6);
  EXPECT_NEAR(arc[1], r * (1 - std::cos(w * t)), 1e-6);
  EXPECT_NEAR(arc[2], w * t, 1e-9);
  const double hitch0 = 1.0;
  const State straight = integrate(*system_, makeState({0, 0, 0, v, 0, -hitch0}), makeControl({0, 0}), steps);
  // RK4 at v h = 0.2 is within a few 1e-6 of the closed form here.
  EXPECT_NEAR(std::tan(0.5 * (straight[2] - straight[5])), std::tan(0.5 * hitch0) * std::exp(-v * t), 1e-5);
}

// The official equations clamp speed and steering: pushing on at the limit holds them there,
// and the position moves at the clamped speed.
TEST_F(OfficialCarWithTrailerTest, SpeedAndSteeringSaturateAtTheirLimits) {
  const State end = integrate(*system_, makeState({0, 0, 0, 3.9, 1.0, 0}), makeControl({4.0, 2.0}), 10);
  EXPECT_EQ(end[3], 4.0);
  EXPECT_EQ(end[4], std::numbers::pi / 3);
  EXPECT_TRUE(system_->stateInBounds(end));
}

TEST_F(OfficialCarWithTrailerTest, NearCoordinatesAreTheScaledSpeedSteeringAndHitchAngle) {
  double out[3];
  system_->nonPoseCoordinates(makeState({5, 5, 0.5, 2.0, -0.5, 0.2}), out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  EXPECT_DOUBLE_EQ(out[1], -0.5 / (std::numbers::pi / 3));
  EXPECT_DOUBLE_EQ(out[2], 0.3 / std::numbers::pi);
  double moved[3];
  system_->nonPoseCoordinates(system_->transform(makeState({5, 5, 0.5, 2.0, -0.5, 0.2}), {1, 2, 2.0}), moved);
  EXPECT_NEAR(moved[2], out[2], 1e-12);  // a pose transform turns both yaws alike
}

}  // namespace
}  // namespace bboe
