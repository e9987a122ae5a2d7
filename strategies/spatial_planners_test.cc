// The planners on a spatial system: the official quadrotor world, with the official script's
// parameters (experiments/official_table2_quadrotor.yaml). Every solution validates, and its
// recorded cost is the 3-D path length, recomputed here from the re-integrated states (the
// path climbs 2 m between the holes, which a planar length would miss).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "framework/scenario/scenario.h"
#include "framework/validation/validator.h"
#include "strategies/registries.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

const Scenario& quadrotorWorld() {
  static const Scenario scenario =
      loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/official/quadrotor_narrow.yaml", systemRegistry());
  return scenario;
}

// The length of (x, y, z) over every step, integrated here without the planners' code.
double spatialLength(const System& system, const Solution& solution) {
  double length = 0.0;
  State x = solution.start;
  for (const Segment& segment : solution.segments) {
    for (long k = std::lround(segment.duration / system.dt()); k > 0; --k) {
      const State next = system.step(x, segment.control);
      length += std::sqrt((next.head<3>() - x.head<3>()).squaredNorm());
      x = next;
    }
  }
  return length;
}

constexpr std::uint64_t kIterationBudget = 200000;

TEST(OfficialQuadrotor, PlannersSolveThroughBothHolesAndValidate) {
  const std::map<std::string, std::map<std::string, std::string>> planners = {
      {"bboe", {{"N", "1"}, {"theta", "0.05"}, {"delta_hr", "6"}, {"gamma", "6"}, {"p_exploit", "0.95"}, {"sampling", "free"}, {"goal_steps_within", "3"}}},
      {"bboe_official", {{"N", "1"}, {"theta", "0.05"}, {"delta_hr", "6"}, {"gamma", "6"}, {"p_exploit", "0.95"}, {"sampling", "free"},
                         {"goal_steps_within", "3"}, {"reverse_propagation", "integrated"}}},
      {"gbrrt", {{"propagations", "7"}, {"delta_hr", "6"}, {"gamma", "6"}, {"p_exploit", "0.95"}, {"random_propagations", "1"}, {"sampling", "free"}}},
      {"rrt", {{"propagations", "7"}, {"goal_bias", "0.05"}, {"sampling", "free"}}},
  };
  const Scenario& world = quadrotorWorld();
  for (const auto& [name, params] : planners) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      std::unique_ptr<Planner> planner = plannerRegistry().make(name);
      for (const auto& [key, value] : params) planner->params().set(key, value);
      PlanningProblem problem;
      problem.scenario = &world;
      problem.seed = seed;
      const PlanResult result = planner->solve(problem, Termination(600.0, kIterationBudget));
      ASSERT_TRUE(result.solution.solved) << name << " seed " << seed;
      const ValidationReport report = validateSolution(world, result.solution);
      EXPECT_TRUE(report.valid) << name << " seed " << seed << ": " << report.verdict;
      EXPECT_NEAR(result.solution.cost, spatialLength(*world.system, result.solution), 1e-6 * result.solution.cost) << name;
    }
  }
}

}  // namespace
}  // namespace bboe
