#include "systems/diff_drive.h"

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

class DiffDriveTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault("diff_drive");
};

TEST_F(DiffDriveTest, DefaultModelMatchesDynobenchUnicycle1) {
  EXPECT_EQ(system_->stateDim(), 3);
  EXPECT_EQ(system_->controlDim(), 2);
  EXPECT_DOUBLE_EQ(system_->dt(), 0.1);
  EXPECT_EQ(system_->minEdgeSteps(), 5);
  EXPECT_EQ(system_->maxEdgeSteps(), 20);
  EXPECT_EQ(system_->controlBounds().lower, makeControl({-0.5, -0.5}));
  EXPECT_EQ(system_->controlBounds().upper, makeControl({0.5, 0.5}));
  EXPECT_EQ(system_->distanceWeights(), makeState({1.0, 1.0, 0.5}));
  EXPECT_EQ(system_->nonPoseDim(), 0);
}

TEST_F(DiffDriveTest, ZeroTurnRateDrivesAStraightLine) {
  const double yaw = 0.7;
  const double v = 0.4;
  const int steps = 20;
  const double t = steps * system_->dt();
  const State end = integrate(*system_, makeState({1.0, -2.0, yaw}), makeControl({v, 0.0}), steps);
  expectStatesNear(*system_, end, makeState({1.0 + v * t * std::cos(yaw), -2.0 + v * t * std::sin(yaw), yaw}), 1e-12);
}

// From pose 0, a constant (v, w) for `steps` steps ends on the circle of radius v / w.
void expectArcOfRadiusVOverW(const System& system, double v, double w, int steps) {
  const double t = steps * system.dt();
  const State end = integrate(system, makeState({0.0, 0.0, 0.0}), makeControl({v, w}), steps);
  const double r = v / w;
  expectStatesNear(system, end, makeState({r * std::sin(w * t), r * (1.0 - std::cos(w * t)), w * t}),
                   arcErrorBound(t, system.dt(), v, w));
}

TEST_F(DiffDriveTest, ConstantTurnRateDrivesAnArcOfRadiusVOverW) { expectArcOfRadiusVOverW(*system_, 0.5, 0.5, 10); }

TEST_F(DiffDriveTest, FootprintIsTheBoxCentredOnThePose) {
  Footprint footprint;
  system_->footprint(makeState({1.0, 2.0, 0.0}), footprint, 0.1);
  ASSERT_EQ(footprint.bodies.size(), 1u);
  const Aabb box = footprint.bodies[0].boundingBox();
  EXPECT_NEAR(box.min_x, 1.0 - 0.25 - 0.1, 1e-12);
  EXPECT_NEAR(box.max_x, 1.0 + 0.25 + 0.1, 1e-12);
  EXPECT_NEAR(box.min_y, 2.0 - 0.125 - 0.1, 1e-12);
  EXPECT_NEAR(box.max_y, 2.0 + 0.125 + 0.1, 1e-12);
  EXPECT_NEAR(system_->boundingRadius(), std::hypot(0.25, 0.125), 1e-12);
}

class OfficialUnicycleTest : public ::testing::Test {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault("official_unicycle");
};

TEST_F(OfficialUnicycleTest, ModelIsTheOfficialBboeUnicycle) {
  EXPECT_EQ(system_->name(), "official_unicycle");
  EXPECT_EQ(system_->controlBounds().lower, makeControl({-5.0, -std::numbers::pi / 2}));
  EXPECT_EQ(system_->controlBounds().upper, makeControl({5.0, std::numbers::pi / 2}));
  EXPECT_EQ(system_->distanceWeights(), makeState({1.0, 1.0, 0.0}));  // (x, y) only
  EXPECT_EQ(system_->minEdgeSteps(), 10);
  EXPECT_EQ(system_->maxEdgeSteps(), 10);
  EXPECT_NE(system_->parameterHash(), systemRegistry().makeDefault("diff_drive")->parameterHash());
}

TEST_F(OfficialUnicycleTest, FullTurnRateAtTopSpeedDrivesAnArcOfRadiusVOverW) {
  expectArcOfRadiusVOverW(*system_, 5.0, std::numbers::pi / 2, 10);
}

TEST_F(OfficialUnicycleTest, FootprintIsADiscPolygonThatHoldsTheDiscWhateverTheYaw) {
  Footprint footprint;
  for (const double yaw : {0.0, 0.4, -2.0}) {
    system_->footprint(makeState({3.0, 4.0, yaw}), footprint);
    ASSERT_EQ(footprint.bodies.size(), 1u);
    ASSERT_EQ(footprint.bodies[0].vertices.size(), 16u);
    for (const Point2& p : footprint.bodies[0].vertices) {
      // Corners beyond the disc by at most 1/cos(pi/16) - 1 = 2 %; the edges' midpoints touch it.
      EXPECT_GE(std::hypot(p.x - 3.0, p.y - 4.0), 0.2 / std::cos(std::numbers::pi / 16));
      EXPECT_LE(std::hypot(p.x - 3.0, p.y - 4.0), 0.2 / std::cos(std::numbers::pi / 16) + 1e-8);
    }
  }
  EXPECT_GE(system_->boundingRadius(), 0.2 / std::cos(std::numbers::pi / 16));
}

}  // namespace
}  // namespace bboe
