#include "framework/planning/planner.h"

#include <gtest/gtest.h>

#include <thread>

namespace bboe {
namespace {

// A planner whose setup takes a known time and whose solve reports the clock it was given.
class SlowSetupPlanner final : public Planner {
 public:
  std::string name() const override { return "slow_setup"; }
  void setup(const PlanningProblem&) override { std::this_thread::sleep_for(std::chrono::milliseconds(150)); }
  PlanResult solve(const PlanningProblem&, const Termination& termination) override {
    PlanResult r;
    r.solution.time_s = termination.elapsedSeconds();
    return r;
  }
};

TEST(SetupAndSolve, SetupIsTimedApartAndExcludedFromPlanningTime) {
  SlowSetupPlanner planner;
  const PlanResult r = setupAndSolve(planner, PlanningProblem{}, 10.0);
  EXPECT_GE(r.solution.setup_time_s, 0.150);
  // The clock starts after setup: solve() sees only its own (near-zero) time.
  EXPECT_LT(r.solution.time_s, 0.150);
}

}  // namespace
}  // namespace bboe
