#include "framework/world/state_validity_checker.h"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

namespace bboe {
namespace {

// A 2 cm square that moves with velocity (u0, u1): small and fast enough relative to dt that
// the tests control exactly which obstacles fall between two steps.
class SlidingSquare final : public System {
 public:
  static constexpr double kSide = 0.02;

  SlidingSquare() : System(description()) {}

  void derivative(const State& /*x*/, const Control& u, State& x_dot) const override {
    x_dot.setZero(3);
    x_dot[0] = u[0];
    x_dot[1] = u[1];
  }
  int nonPoseDim() const override { return 0; }
  void nonPoseCoordinates(const State& /*x*/, double* /*out*/) const override {}
  void footprint(const State& x, Footprint& out, double inflation) const override {
    out.bodies.resize(1);
    out.bodies[0] = orientedBox(x[0], x[1], x[2], kSide, kSide, inflation);
  }
  double boundingRadius() const override { return kSide / std::numbers::sqrt2; }

 protected:
  void hashExtraParameters(std::uint64_t& /*hash*/) const override {}

 private:
  static SystemDescription description() {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    SystemDescription d;
    d.name = "sliding_square";
    d.state_dim = 3;
    d.control_dim = 2;
    d.state_bounds = {State{{-kInf, -kInf, -std::numbers::pi}}, State{{kInf, kInf, std::numbers::pi}}};
    d.control_bounds = {Control{{-1.0, -1.0}}, Control{{1.0, 1.0}}};
    d.dt = 0.1;
    d.angle_indices = {2};
    d.distance_weights = State{{1.0, 1.0, 1.0}};
    return d;
  }
};

Polygon box(double x0, double y0, double x1, double y1) { return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

const Aabb kBounds{-5.0, -5.0, 5.0, 5.0};
const State kOrigin{{0.0, 0.0, 0.0}};
// 0.1 m per step: after step k the square covers x in [0.1 k - 0.01, 0.1 k + 0.01].
const Control kForward{{1.0, 0.0}};

TEST(StateValidityCheckerTest, StateValidityCombinesStateBoundsAndTheWorld) {
  const SlidingSquare system;
  const World world(kBounds, {box(1.0, -1.0, 2.0, 1.0)});
  const StateValidityChecker checker(system, world);
  ValidityWorkspace ws;
  EXPECT_TRUE(checker.isValid(kOrigin, ws));
  EXPECT_FALSE(checker.isValid(State{{1.5, 0.0, 0.0}}, ws));                    // in the obstacle
  EXPECT_FALSE(checker.isValid(State{{4.995, 0.0, 0.0}}, ws));                  // past the bounds
  EXPECT_FALSE(checker.isValid(State{{0.0, 0.0, 4.0}}, ws));                    // yaw out of range
  EXPECT_FALSE(checker.isValid(State{{0.0, std::nan(""), 0.0}}, ws));           // not finite
}

TEST(StateValidityCheckerTest, AWallThinnerThanOneStepIsSteppedOver) {
  const SlidingSquare system;
  // Between the squares after steps 5 ([0.49, 0.51]) and 6 ([0.59, 0.61]).
  const World world(kBounds, {box(0.53, -1.0, 0.57, 1.0)});
  const StateValidityChecker checker(system, world);
  ValidityWorkspace ws;
  State end;
  EXPECT_EQ(checker.propagate(kOrigin, kForward, 10, end, ws), 10);
  EXPECT_NEAR(end[0], 1.0, 1e-12);
}

TEST(StateValidityCheckerTest, AWallThickerThanOneStepStopsTheMotionAtTheLastValidStep) {
  const SlidingSquare system;
  const World world(kBounds, {box(0.53, -1.0, 0.8, 1.0)});
  const StateValidityChecker checker(system, world);
  ValidityWorkspace ws;
  State end;
  EXPECT_EQ(checker.propagate(kOrigin, kForward, 10, end, ws), 5);
  EXPECT_NEAR(end[0], 0.5, 1e-12);
  EXPECT_TRUE(checker.isValid(end, ws));
}

TEST(StateValidityCheckerTest, AnInvalidStartTakesNoStep) {
  const SlidingSquare system;
  const World world(kBounds, {box(-0.5, -0.5, 0.5, 0.5)});
  const StateValidityChecker checker(system, world);
  ValidityWorkspace ws;
  State end;
  EXPECT_EQ(checker.propagate(kOrigin, kForward, 10, end, ws), 0);
  EXPECT_EQ(end, kOrigin);
}

TEST(StateValidityCheckerTest, InflationTurnsANearMissIntoACollision) {
  const SlidingSquare system;
  const double clearance = 1e-7;
  const World world(kBounds, {box(SlidingSquare::kSide / 2 + clearance, -1.0, 1.0, 1.0)});
  ValidityWorkspace ws;
  EXPECT_TRUE(StateValidityChecker(system, world, 0.0).isValid(kOrigin, ws));
  EXPECT_FALSE(StateValidityChecker(system, world, 1e-6).isValid(kOrigin, ws));
}

}  // namespace
}  // namespace bboe
