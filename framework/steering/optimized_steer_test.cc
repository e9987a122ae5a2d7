#include "framework/steering/optimized_steer.h"

#include <gtest/gtest.h>

#include "systems/system_registry.h"

namespace bboe {
namespace {

// A target 20 steps of a known control away is reachable: the optimum lands on it, within the
// bounds, and `end` is where the controls lead.
TEST(OptimizedSteer, ReachesAStateTheSystemCanReach) {
  for (const char* name : {"unicycle", "car_with_trailer"}) {
    const auto system = systemRegistry().makeDefault(name);
    State from = State::Zero(system->stateDim());
    from[0] = 3.0;
    from[1] = 2.0;
    Control u = system->controlBounds().upper * 0.5;
    State target = from;
    for (int k = 0; k < 20; ++k) target = system->step(target, u);
    const OptimizedSteer steer = optimizeSteer(*system, from, target, {20, 200, 1e9});
    EXPECT_LT(steer.error, 1e-4) << name;
    State x = from;
    for (const Control& c : steer.controls) {
      EXPECT_TRUE(system->controlInBounds(c)) << name;
      x = system->step(x, c);
    }
    EXPECT_LT((x - steer.end).norm(), 1e-12) << name;
  }
}

}  // namespace
}  // namespace bboe
