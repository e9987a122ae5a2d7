// Every system is pose-equivariant: integrating from pose 0 and moving the result to a pose
// equals integrating from the moved start. The bundle relies on this to reuse its edges.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "systems/system_registry.h"
#include "systems/system_test_support.h"

namespace bboe {
namespace {

using testing::expectStatesNear;

// A random in-bounds local start at pose 0 (its non-pose components drawn until the state is
// valid, e.g. within the car's hitch limit) and a random in-bounds control, from a fixed seed.
struct Sample {
  State start;
  Control control;
};

double drawWithin(double lower, double upper, std::mt19937& rng) {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return 0.0;
  return std::uniform_real_distribution<double>(lower, upper)(rng);
}

Sample randomSample(const System& system, std::mt19937& rng) {
  Sample s{State::Zero(system.stateDim()), Control::Zero(system.controlDim())};
  do {
    for (int i = 3; i < system.stateDim(); ++i) {
      s.start[i] = drawWithin(system.stateBounds().lower[i], system.stateBounds().upper[i], rng);
    }
  } while (!system.stateInBounds(s.start));
  for (int i = 0; i < system.controlDim(); ++i) {
    s.control[i] = drawWithin(system.controlBounds().lower[i], system.controlBounds().upper[i], rng);
  }
  return s;
}

// z moves spatial systems, yaw planar ones; each ignores the other.
constexpr Pose kPoses[4] = {{0.0, 0.0, 0.0, 0.0}, {3.0, -1.5, 0.9, 2.5}, {-7.25, 2.0, -2.8, -4.0}, {0.5, 12.0, 3.1, 0.75}};

// The contract (systems/system.h): the largest component-wise gap, over random starts and
// controls, poses and every step of a longest edge, between integrating then transforming and
// transforming then integrating.
double equivarianceError(const System& system) {
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const Sample sample = randomSample(system, rng);
    for (const Pose& pose : kPoses) {
      State local = sample.start;
      State world = system.transform(sample.start, pose);
      for (int step = 0; step < system.maxEdgeSteps(); ++step) {
        local = system.step(local, sample.control);
        world = system.step(world, sample.control);
        worst = std::max(worst, testing::stateDelta(system, system.transform(local, pose), world).cwiseAbs().maxCoeff());
      }
    }
  }
  return worst;
}

class PoseTransformTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault(GetParam());
};

TEST_P(PoseTransformTest, IntegrationCommutesWithTransform) { EXPECT_LT(equivarianceError(*system_), 1e-9); }

TEST_P(PoseTransformTest, InverseTransformUndoesTransform) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    State local = randomSample(*system_, rng).start;
    local[0] = 4.0 * trial - 3.0;
    local[1] = 1.5 - trial;
    local[2] = -3.0 + 1.4 * trial;
    for (const Pose& pose : kPoses) {
      expectStatesNear(*system_, system_->inverseTransform(system_->transform(local, pose), pose), local, 1e-12);
    }
  }
}

TEST_P(PoseTransformTest, NonPoseCoordinatesAreInvariant) {
  std::mt19937 rng(13);
  const Sample sample = randomSample(*system_, rng);
  double local[kMaxStateDim];
  double world[kMaxStateDim];
  system_->nonPoseCoordinates(sample.start, local);
  for (const Pose& pose : kPoses) {
    system_->nonPoseCoordinates(system_->transform(sample.start, pose), world);
    for (int i = 0; i < system_->nonPoseDim(); ++i) EXPECT_NEAR(world[i], local[i], 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AllSystems, PoseTransformTest, ::testing::ValuesIn(systemRegistry().names()));

// A point mass whose velocity (vx, vy) is in the world frame, driven by a body-frame thrust and
// turn rate: the natural reading of (x, y, yaw, vx, vy). Placing an edge rotates its path but,
// by default, not its velocity, so the check above must fail for it; rotating the velocity
// (rotateNonPose) is what keeps the contract.
class WorldFrameVelocity final : public System {
 public:
  explicit WorldFrameVelocity(bool rotates_velocity) : System(description()), rotates_velocity_(rotates_velocity) {}
  void derivative(const State& x, const Control& u, State& x_dot) const override {
    x_dot.resize(5);
    x_dot << x[3], x[4], u[1], u[0] * std::cos(x[2]), u[0] * std::sin(x[2]);
  }
  int nonPoseDim() const override { return 2; }
  void nonPoseCoordinates(const State& x, double* out) const override {  // the body-frame velocity
    out[0] = std::cos(x[2]) * x[3] + std::sin(x[2]) * x[4];
    out[1] = -std::sin(x[2]) * x[3] + std::cos(x[2]) * x[4];
  }
  void footprint(const State&, Footprint& out, double) const override { out = Footprint{}; }
  double boundingRadius() const override { return 0.1; }
  double sweepDeviation(const State&, const Control&, double) const override { return 0.0; }  // no footprint

 protected:
  void rotateNonPose(State& x, double yaw) const override {
    if (!rotates_velocity_) return;
    const double vx = x[3], vy = x[4];
    x[3] = std::cos(yaw) * vx - std::sin(yaw) * vy;
    x[4] = std::sin(yaw) * vx + std::cos(yaw) * vy;
  }
  void hashExtraParameters(std::uint64_t&) const override {}

 private:
  static SystemDescription description() {
    SystemDescription d;
    d.name = "world_frame_velocity";
    d.state_dim = 5;
    d.control_dim = 2;
    d.state_bounds = {testing::makeState({-1e9, -1e9, -M_PI, -2, -2}), testing::makeState({1e9, 1e9, M_PI, 2, 2})};
    d.control_bounds = {testing::makeControl({-1, -1}), testing::makeControl({1, 1})};
    d.min_edge_steps = 5;
    d.max_edge_steps = 10;
    d.angle_indices = {2};
    d.distance_weights = testing::makeState({1, 1, 1, 1, 1});
    return d;
  }
  bool rotates_velocity_;
};

TEST(PoseEquivariance, AWorldFrameVelocityModelFailsTheCheckUnlessItRotatesItsVelocity) {
  EXPECT_GT(equivarianceError(WorldFrameVelocity(false)), 1e-3);
  EXPECT_LT(equivarianceError(WorldFrameVelocity(true)), 1e-9);
  const WorldFrameVelocity rotating(true);
  const State local = testing::makeState({0.3, -0.2, 0.4, 1.0, -0.5});
  for (const Pose& pose : kPoses)
    testing::expectStatesNear(rotating, rotating.inverseTransform(rotating.transform(local, pose), pose), local, 1e-12);
}

}  // namespace
}  // namespace bboe
