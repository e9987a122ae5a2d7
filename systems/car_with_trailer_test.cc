#include "systems/car_with_trailer.h"

#include <cmath>
#include <numbers>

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

class CarWithTrailerTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault("car_with_trailer");
  const CarWithTrailer& car_ = dynamic_cast<const CarWithTrailer&>(*system_);
};

TEST_F(CarWithTrailerTest, DefaultModelMatchesDynobenchCar1) {
  EXPECT_EQ(system_->stateDim(), 4);
  EXPECT_EQ(system_->angleIndices(), (std::vector<int>{2, 3}));
  EXPECT_EQ(system_->controlBounds().lower, makeControl({-0.1, -1.047198}));
  EXPECT_EQ(system_->controlBounds().upper, makeControl({0.5, 1.047198}));
  EXPECT_EQ(system_->distanceWeights(), makeState({1.0, 1.0, 0.5, 0.5}));
  EXPECT_DOUBLE_EQ(car_.parameters().wheelbase, 0.25);
  EXPECT_DOUBLE_EQ(car_.parameters().hitch_length, 0.5);
  EXPECT_NEAR(car_.parameters().max_hitch_angle, std::numbers::pi / 4, 1e-6);
}

TEST_F(CarWithTrailerTest, StraightSteeringKeepsAnAlignedTrailerAligned) {
  const double yaw = -2.0;
  const double v = 0.5;
  const int steps = 30;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({0.0, 1.0, yaw, yaw}), makeControl({v, 0.0}), steps);
  expectStatesNear(*system_, end, makeState({v * t * std::cos(yaw), 1.0 + v * t * std::sin(yaw), yaw, yaw}), 1e-12);
}

TEST_F(CarWithTrailerTest, StraightSteeringStraightensTheHitchAngle) {
  // With yaw0 fixed, the hitch angle b obeys b' = -(v/d) sin b: tan(b/2) = tan(b0/2) exp(-v t / d).
  const double b0 = 0.6;
  const double v = 0.5;
  const double d = car_.parameters().hitch_length;
  const int steps = 30;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({0.0, 0.0, 0.0, -b0}), makeControl({v, 0.0}), steps);
  const double b = 2.0 * std::atan(std::tan(b0 / 2.0) * std::exp(-v * t / d));
  EXPECT_NEAR(end[2] - end[3], b, 1e-7);
}

TEST_F(CarWithTrailerTest, SteeringDrivesTheCarOnTheTurningRadiusArc) {
  const double v = 0.3;
  const double phi = 0.4;
  const double w = v * std::tan(phi) / car_.parameters().wheelbase;
  const double r = car_.parameters().wheelbase / std::tan(phi);
  const int steps = 20;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({0.0, 0.0, 0.0, 0.0}), makeControl({v, phi}), steps);
  const double tolerance = arcErrorBound(t, system_->dt(), v, w);
  EXPECT_NEAR(end[0], r * std::sin(w * t), tolerance);
  EXPECT_NEAR(end[1], r * (1.0 - std::cos(w * t)), tolerance);
  EXPECT_NEAR(end[2], w * t, 1e-12);
}

TEST_F(CarWithTrailerTest, JackknifedStatesAreOutOfBounds) {
  const double limit = car_.parameters().max_hitch_angle;
  EXPECT_TRUE(system_->stateInBounds(makeState({0.0, 0.0, 0.1, 0.1 - limit + 1e-6})));
  EXPECT_FALSE(system_->stateInBounds(makeState({0.0, 0.0, 0.1, 0.1 - limit - 1e-6})));
  // The hitch angle wraps: yaw0 = pi - 0.1, yaw1 = -pi + 0.1 is a 0.2 rad hitch.
  EXPECT_TRUE(system_->stateInBounds(makeState({0.0, 0.0, std::numbers::pi - 0.1, -std::numbers::pi + 0.1})));
  double hitch = 0.0;
  system_->nonPoseCoordinates(makeState({0.0, 0.0, std::numbers::pi - 0.1, -std::numbers::pi + 0.1}), &hitch);
  EXPECT_NEAR(hitch, -0.2, 1e-12);
}

TEST_F(CarWithTrailerTest, TrailerBoxSitsHitchLengthBehindAlongItsYaw) {
  Footprint footprint;
  const double yaw1 = std::numbers::pi / 2;
  system_->footprint(makeState({1.0, 1.0, std::numbers::pi / 2 + 0.3, yaw1}), footprint);
  ASSERT_EQ(footprint.bodies.size(), 2u);
  const Aabb trailer = footprint.bodies[1].boundingBox();
  // Pointing along +y, the trailer (0.3 long, 0.25 wide) is centred at (1, 1 - 0.5).
  EXPECT_NEAR(trailer.min_x, 1.0 - 0.125, 1e-12);
  EXPECT_NEAR(trailer.max_x, 1.0 + 0.125, 1e-12);
  EXPECT_NEAR(trailer.min_y, 0.5 - 0.15, 1e-12);
  EXPECT_NEAR(trailer.max_y, 0.5 + 0.15, 1e-12);
}

TEST_F(CarWithTrailerTest, BoundingRadiusHoldsEveryBodyCorner) {
  Footprint footprint;
  const State x = makeState({2.0, -1.0, 0.3, -0.4});
  system_->footprint(x, footprint);
  double farthest = 0.0;
  for (const Polygon& body : footprint.bodies) {
    for (const Point2& p : body.vertices) farthest = std::max(farthest, std::hypot(p.x - x[0], p.y - x[1]));
  }
  EXPECT_LE(farthest, system_->boundingRadius() + 1e-12);
  // The trailer's rear corners reach exactly that far.
  EXPECT_NEAR(farthest, system_->boundingRadius(), 1e-12);
}

}  // namespace
}  // namespace bboe
