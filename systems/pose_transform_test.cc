// Every system is pose-equivariant: integrating from pose 0 and moving the result to a pose
// equals integrating from the moved start. The bundle relies on this to reuse its edges.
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

class PoseTransformTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::shared_ptr<const System> system_ = systemRegistry().makeDefault(GetParam());
  const Pose2 poses_[4] = {{0.0, 0.0, 0.0}, {3.0, -1.5, 0.9}, {-7.25, 2.0, -2.8}, {0.5, 12.0, 3.1}};
};

TEST_P(PoseTransformTest, IntegrationCommutesWithTransform) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Sample sample = randomSample(*system_, rng);
    for (const Pose2& pose : poses_) {
      State local = sample.start;
      State world = system_->transform(sample.start, pose);
      for (int step = 0; step < system_->maxEdgeSteps(); ++step) {
        local = system_->step(local, sample.control);
        world = system_->step(world, sample.control);
        expectStatesNear(*system_, system_->transform(local, pose), world, 1e-9);
      }
    }
  }
}

TEST_P(PoseTransformTest, InverseTransformUndoesTransform) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    State local = randomSample(*system_, rng).start;
    local[0] = 4.0 * trial - 3.0;
    local[1] = 1.5 - trial;
    local[2] = -3.0 + 1.4 * trial;
    for (const Pose2& pose : poses_) {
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
  for (const Pose2& pose : poses_) {
    system_->nonPoseCoordinates(system_->transform(sample.start, pose), world);
    for (int i = 0; i < system_->nonPoseDim(); ++i) EXPECT_NEAR(world[i], local[i], 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AllSystems, PoseTransformTest, ::testing::ValuesIn(systemRegistry().names()));

}  // namespace
}  // namespace bboe
