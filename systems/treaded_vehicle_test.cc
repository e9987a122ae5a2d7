#include "systems/treaded_vehicle.h"

#include <cmath>

#include <gtest/gtest.h>

#include "systems/system_registry.h"
#include "systems/system_test_support.h"

namespace bboe {
namespace {

using testing::expectStatesNear;
using testing::integrate;
using testing::makeControl;
using testing::makeState;

class TreadedVehicleTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault("treaded_vehicle");
};

TEST_F(TreadedVehicleTest, ModelIsTheOfficialTreadedVehicle) {
  EXPECT_EQ(system_->stateDim(), 5);
  EXPECT_EQ(system_->controlBounds().upper, makeControl({10.0, 10.0}));
  EXPECT_DOUBLE_EQ(system_->stateBounds().upper[4], 5.0);
  EXPECT_EQ(system_->distanceWeights(), makeState({1, 1, 0, 0.25, 0.25}));
}

TEST_F(TreadedVehicleTest, EqualTreadsDriveStraightOpposedTreadsTurnInPlace) {
  const int steps = 10;
  const double t = steps * system_->dt();
  const State straight = integrate(*system_, makeState({1, 1, 0.5, 2, 2}), makeControl({0, 0}), steps);
  expectStatesNear(*system_, straight, makeState({1 + 2 * t * std::cos(0.5), 1 + 2 * t * std::sin(0.5), 0.5, 2, 2}), 1e-12);
  const State spin = integrate(*system_, makeState({1, 1, 0, -0.5, 0.5}), makeControl({0, 0}), steps);
  expectStatesNear(*system_, spin, makeState({1, 1, 1.0 * t, -0.5, 0.5}), 1e-12);  // (v_r - v_l) / 1 m
}

// Unequal constant treads: an arc of radius (v_l + v_r) / 2 / yaw rate.
TEST_F(TreadedVehicleTest, UnequalTreadsDriveAnArc) {
  const double vl = 1.0, vr = 2.0;
  const int steps = 10;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({0, 0, 0, vl, vr}), makeControl({0, 0}), steps);
  const double w = vr - vl, r = 0.5 * (vl + vr) / w;
  EXPECT_NEAR(end[0], r * std::sin(w * t), 1e-6);
  EXPECT_NEAR(end[1], r * (1 - std::cos(w * t)), 1e-6);
  EXPECT_NEAR(end[2], w * t, 1e-12);
}

TEST_F(TreadedVehicleTest, TreadSpeedsSaturate) {
  const State end = integrate(*system_, makeState({0, 0, 0, 4.5, -4.5}), makeControl({10, -10}), 5);
  EXPECT_EQ(end[3], 5.0);
  EXPECT_EQ(end[4], -5.0);
  double near[2];
  system_->nonPoseCoordinates(end, near);
  EXPECT_DOUBLE_EQ(near[0], 1.0);
  EXPECT_DOUBLE_EQ(near[1], -1.0);
}

}  // namespace
}  // namespace bboe
