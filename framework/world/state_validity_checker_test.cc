#include "framework/world/state_validity_checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "systems/system_registry.h"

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
  // It translates at a constant velocity: each step's motion is its chord.
  double sweepDeviation(const State&, const Control&, double) const override { return rigidBodyDeviation(0.0, 0.0, 0.0, 0.0); }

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

TEST(StateValidityCheckerTest, AWallThinnerThanOneStepIsNotSteppedOver) {
  const SlidingSquare system;
  // Between the squares after steps 5 ([0.49, 0.51]) and 6 ([0.59, 0.61]): both states are
  // clear, the sweep between them is not.
  const World world(kBounds, {box(0.53, -1.0, 0.57, 1.0)});
  const StateValidityChecker checker(system, world);
  ValidityWorkspace ws;
  EXPECT_TRUE(checker.isValid(State{{0.5, 0.0, 0.0}}, ws));
  EXPECT_TRUE(checker.isValid(State{{0.6, 0.0, 0.0}}, ws));
  State end;
  EXPECT_EQ(checker.propagate(kOrigin, kForward, 10, end, ws), 5);
  EXPECT_NEAR(end[0], 0.5, 1e-12);
  EXPECT_FALSE(checker.isValidStep(end, kForward, system.step(end, kForward), ws));
}

TEST(StateValidityCheckerTest, ASweepPastAnObstacleCornerWithClearanceIsValid) {
  const SlidingSquare system;
  // The square slides along y = 0; the obstacle's corner at (0.55, 0.02) is 1 cm clear of it.
  const World world(kBounds, {box(0.53, 0.02, 0.57, 1.0)});
  const StateValidityChecker checker(system, world);
  ValidityWorkspace ws;
  State end;
  EXPECT_EQ(checker.propagate(kOrigin, kForward, 10, end, ws), 10);
}

TEST(StateValidityCheckerTest, ADiagonalSweepClipsACornerThatNeitherStateTouches) {
  const SlidingSquare system;
  // Moving (+0.1, +0.1) per step from (0.45, 0.45) to (0.55, 0.55): the corner (0.51, 0.49) of
  // this box lies between the two squares, off both, but on the swept band.
  const World world(kBounds, {box(0.51, 0.3, 0.7, 0.49)});
  const StateValidityChecker checker(system, world);
  ValidityWorkspace ws;
  const State from{{0.45, 0.45, 0.0}};
  const Control diagonal{{1.0, 1.0}};
  const State to = system.step(from, diagonal);
  EXPECT_TRUE(checker.isValid(from, ws));
  EXPECT_TRUE(checker.isValid(to, ws));
  EXPECT_FALSE(checker.isValidStep(from, diagonal, to, ws));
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

namespace bboe {
namespace {

// The official unicycle's disc against a box obstacle: in contact whenever its centre is
// closer than the radius to the box, whatever the direction (the official test is
// distance < radius); the polygon may refuse up to 2 % further out, never less.
TEST(CircleFootprintContact, TheDiscCollidesWithinItsRadiusInEveryDirection) {
  const std::shared_ptr<const System> system = systemRegistry().makeDefault("official_unicycle");
  const World world({0, 0, 10, 10}, {Polygon{{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}});
  const StateValidityChecker checker(*system, world);
  ValidityWorkspace ws;
  const double r = 0.2;
  for (int i = 0; i < 72; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 72;
    // The box's nearest point to a centre at angle a from the box centre, pushed out along
    // the box's outward direction there.
    const double dx = std::cos(a), dy = std::sin(a);
    const double s = std::min(1.0 / std::max(std::abs(dx), 1e-12), 1.0 / std::max(std::abs(dy), 1e-12));
    const Point2 edge{5.0 + s * dx, 5.0 + s * dy};
    const bool corner = std::abs(std::abs(edge.x - 5.0) - 1.0) < 1e-9 && std::abs(std::abs(edge.y - 5.0) - 1.0) < 1e-9;
    const double nx = corner ? dx : (std::abs(edge.x - 5.0) > std::abs(edge.y - 5.0) ? (dx > 0 ? 1.0 : -1.0) : 0.0);
    const double ny = corner ? dy : (nx == 0.0 ? (dy > 0 ? 1.0 : -1.0) : 0.0);
    State touching(3), clear(3);
    const double yaw = a - std::numbers::pi;  // any yaw in [-pi, pi): the disc does not turn
    touching << edge.x + nx * (r - 1e-6), edge.y + ny * (r - 1e-6), yaw;
    clear << edge.x + nx * (r * 1.03), edge.y + ny * (r * 1.03), yaw;
    EXPECT_FALSE(checker.isValid(touching, ws)) << "angle " << a;
    EXPECT_TRUE(checker.isValid(clear, ws)) << "angle " << a;
  }
}

TEST(CircleFootprintContact, TheDiscStaysItsRadiusInsideTheWalls) {
  const std::shared_ptr<const System> system = systemRegistry().makeDefault("official_unicycle");
  const World world({0, 0, 10, 10}, {});
  const StateValidityChecker checker(*system, world);
  ValidityWorkspace ws;
  State x(3);
  x << 0.2 - 1e-6, 5.0, 0.0;
  EXPECT_FALSE(checker.isValid(x, ws));
  x << 0.21, 5.0, 1.0;
  EXPECT_TRUE(checker.isValid(x, ws));
}

}  // namespace
}  // namespace bboe
