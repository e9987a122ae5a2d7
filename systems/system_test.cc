// The base System's behaviour, on a minimal test system and on diff_drive.
#include "systems/system.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "systems/base_description.h"
#include "systems/system_registry.h"
#include "systems/system_test_support.h"

namespace bboe {
namespace {

using testing::makeControl;
using testing::makeState;

// x' = -x on every component: one RK4 step multiplies by the 4th-order Taylor polynomial of exp(-h).
class DecaySystem final : public System {
 public:
  DecaySystem() : System(description()) {}

  void derivative(const State& x, const Control& /*u*/, State& x_dot) const override { x_dot = -x; }
  int nonPoseDim() const override { return 0; }
  void nonPoseCoordinates(const State& /*x*/, double* /*out*/) const override {}
  void footprint(const State& x, Footprint& out, double inflation) const override {
    out.bodies.resize(1);
    placeOrientedBox(out.bodies[0], x[0], x[1], x[2], 1.0, 1.0, inflation);
  }
  double boundingRadius() const override { return std::sqrt(0.5); }
  // |x''| = |x| on every component; the tests keep |x| below 10.
  double sweepDeviation(const State&, const Control&, double) const override {
    return rigidBodyDeviation(10.0, 10.0, 10.0, boundingRadius());
  }
  using System::orientedBox;

 protected:
  void hashExtraParameters(std::uint64_t& /*hash*/) const override {}

 private:
  static SystemDescription description() {
    SystemDescription d = baseDescription("decay", {"x", "y", "yaw"}, {"unused"}, {2});
    d.control_bounds.lower = makeControl({-1.0});
    d.control_bounds.upper = makeControl({1.0});
    d.dt = 0.2;
    d.distance_weights = makeState({1.0, 1.0, 0.5});
    return d;
  }
};

double signedArea(const Polygon& polygon) {
  double twice_area = 0.0;
  const auto& v = polygon.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % v.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice_area;
}

TEST(SystemTest, StepIsOneClassicRk4Step) {
  const DecaySystem system;
  const double h = system.dt();
  const double factor = 1.0 - h + h * h / 2.0 - h * h * h / 6.0 + h * h * h * h / 24.0;
  const State x = makeState({1.0, -2.0, 0.5});
  const State next = system.step(x, makeControl({0.0}));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(next[i], factor * x[i], 1e-15);
}

TEST(SystemTest, StepWrapsAngleComponents) {
  const auto system = systemRegistry().makeDefault("diff_drive");
  const State next = system->step(makeState({0.0, 0.0, std::numbers::pi - 0.01}), makeControl({0.0, 0.5}));
  EXPECT_NEAR(next[2], -std::numbers::pi + 0.04, 1e-12);
}

TEST(SystemTest, DistanceGivesXAndYTheFirstWeight) {
  const DecaySystem system;
  const State origin = makeState({0.0, 0.0, 0.0});
  EXPECT_NEAR(system.distance(makeState({3.0, 4.0, 0.0}), origin), 5.0, 1e-12);
  EXPECT_NEAR(system.distance(makeState({0.0, 0.0, 1.0}), origin), 0.5, 1e-12);
  EXPECT_NEAR(system.distance(makeState({3.0, 4.0, 2.0}), origin), std::sqrt(26.0), 1e-12);
  EXPECT_NEAR(system.positionDistance(makeState({3.0, 4.0, 2.0}), origin), 5.0, 1e-12);
}

TEST(SystemTest, DistanceWrapsAroundPi) {
  const DecaySystem system;
  const State a = makeState({0.0, 0.0, std::numbers::pi - 0.01});
  const State b = makeState({0.0, 0.0, -std::numbers::pi + 0.01});
  EXPECT_NEAR(system.distance(a, b), 0.5 * 0.02, 1e-12);
  EXPECT_NEAR(system.distance(b, a), 0.5 * 0.02, 1e-12);
}

TEST(SystemTest, StateInBoundsNeedsFiniteComponentsButLeavesXYToTheWorld) {
  const DecaySystem system;
  EXPECT_TRUE(system.stateInBounds(makeState({1e9, -1e9, 3.0})));
  EXPECT_FALSE(system.stateInBounds(makeState({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0})));
  EXPECT_FALSE(system.stateInBounds(makeState({std::numeric_limits<double>::infinity(), 0.0, 0.0})));
  EXPECT_FALSE(system.stateInBounds(makeState({0.0, 0.0, 3.5})));
  EXPECT_FALSE(system.stateInBounds(makeState({0.0, 0.0})));
}

TEST(SystemTest, ControlInBoundsChecksEveryComponent) {
  const DecaySystem system;
  EXPECT_TRUE(system.controlInBounds(makeControl({1.0})));
  EXPECT_FALSE(system.controlInBounds(makeControl({1.0 + 1e-9})));
  EXPECT_FALSE(system.controlInBounds(makeControl({std::numeric_limits<double>::quiet_NaN()})));
}

TEST(SystemTest, TransformRotatesThenTranslatesAndAddsYaw) {
  const DecaySystem system;
  const State world = system.transform(makeState({1.0, 0.0, 0.25}), Pose{2.0, 3.0, std::numbers::pi / 2});
  testing::expectStatesNear(system, world, makeState({2.0, 4.0, std::numbers::pi / 2 + 0.25}), 1e-12);
  const State wrapped = system.transform(makeState({0.0, 0.0, 3.0}), Pose{0.0, 0.0, 1.0});
  EXPECT_NEAR(wrapped[2], 4.0 - 2.0 * std::numbers::pi, 1e-12);
}

TEST(SystemTest, OrientedBoxIsCounterClockwiseAndGrownOnEachSide) {
  const Polygon box = DecaySystem::orientedBox(1.0, 2.0, 0.8, 0.5, 0.25, 0.1);
  ASSERT_EQ(box.vertices.size(), 4u);
  EXPECT_NEAR(signedArea(box), (0.5 + 0.2) * (0.25 + 0.2), 1e-12);
  double cx = 0.0, cy = 0.0;
  for (const Point2& p : box.vertices) {
    cx += p.x / 4.0;
    cy += p.y / 4.0;
  }
  EXPECT_NEAR(cx, 1.0, 1e-12);
  EXPECT_NEAR(cy, 2.0, 1e-12);
  // The first edge runs along the heading.
  const double edge_yaw = std::atan2(box.vertices[1].y - box.vertices[0].y, box.vertices[1].x - box.vertices[0].x);
  EXPECT_NEAR(edge_yaw, 0.8, 1e-12);
}

TEST(SystemTest, FootprintReusesTheCallersStorage) {
  const DecaySystem system;
  Footprint footprint;
  system.footprint(makeState({0.0, 0.0, 0.0}), footprint, 0.0);
  const Point2* storage = footprint.bodies[0].vertices.data();
  system.footprint(makeState({1.0, 2.0, 0.5}), footprint, 0.1);
  EXPECT_EQ(footprint.bodies[0].vertices.data(), storage);
}

TEST(SystemTest, ParameterHashIsStableAcrossInstances) {
  EXPECT_EQ(DecaySystem().parameterHash(), DecaySystem().parameterHash());
  EXPECT_NE(DecaySystem().parameterHash(), systemRegistry().makeDefault("diff_drive")->parameterHash());
}

}  // namespace
}  // namespace bboe
