#include "framework/optimization/trajectory_optimizer.h"

#include <gtest/gtest.h>

#include "framework/core/input_error.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

// A 40-step zigzag (5 steps at one control, 5 at another) reaches a goal that far fewer steps
// reach: the optimum has fewer steps, stays within the bounds and ends on the goal.
TEST(TrajectoryOptimizer, ShortensAZigzagToTheSameGoal) {
  for (const char* name : {"diff_drive", "unicycle", "car_with_trailer"}) {
    const auto system = systemRegistry().makeDefault(name);
    const ControlBounds& bounds = system->controlBounds();
    State start = State::Zero(system->stateDim());
    std::vector<Control> zigzag;
    for (int k = 0; k < 40; ++k) {
      Control u = (k / 5) % 2 == 0 ? Control(0.6 * bounds.upper) : Control(0.3 * bounds.upper + 0.3 * bounds.lower);
      zigzag.push_back(u);
    }
    State goal = start;
    for (const Control& u : zigzag) goal = system->step(goal, u);
    TrajectoryOptimizerOptions options;
    const OptimizedTrajectory result = optimizeTrajectory(*system, start, goal, zigzag, options);
    ASSERT_TRUE(result.improved) << name << ": " << result.why;
    EXPECT_LT(result.controls.size(), zigzag.size()) << name;
    State x = start;
    for (const Control& u : result.controls) {
      EXPECT_TRUE(system->controlInBounds(u)) << name;
      x = system->step(x, u);
    }
    EXPECT_LE(system->distance(x, goal), options.goal_tolerance) << name;
    EXPECT_DOUBLE_EQ(system->distance(x, goal), result.goal_error) << name;
  }
}

TEST(TrajectoryOptimizer, KeepsAOneStepMotionAndSaysWhy) {
  const auto system = systemRegistry().makeDefault("diff_drive");
  const State start = State::Zero(3);
  const std::vector<Control> one{Control(system->controlBounds().upper)};
  const OptimizedTrajectory result = optimizeTrajectory(*system, start, system->step(start, one[0]), one, {});
  EXPECT_FALSE(result.improved);
  EXPECT_EQ(result.controls.size(), 1u);
  EXPECT_EQ(result.solves, 0);
  EXPECT_NE(result.why.find("fewer than two steps"), std::string::npos);
}

TEST(TrajectoryOptimizer, OptionsNameTheFieldTheyRefuse) {
  TrajectoryOptimizerOptions options;
  options.min_time_scale = 0.0;
  try {
    options.check("manifest.yaml");
    FAIL() << "accepted a zero time scale";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("min_time_scale"), std::string::npos) << e.what();
  }
  options = {};
  options.goal_tolerance = -1.0;
  EXPECT_THROW(options.check("manifest.yaml"), InputError);
  EXPECT_NO_THROW(TrajectoryOptimizerOptions{}.check("manifest.yaml"));
}

}  // namespace
}  // namespace bboe
