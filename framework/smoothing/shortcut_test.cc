#include "framework/smoothing/shortcut.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "framework/solution/solution_steps.h"
#include "framework/validation/validator.h"
#include "framework/world/state_validity_checker.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

struct RandomCase {
  Scenario scenario;
  Solution solution;
};

// A random world of boxes and a random collision-free wander through it: point turns and
// drives of random lengths, each retried with a new control where it would collide. The goal
// is where the wander ends.
RandomCase randomCase(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto system = systemRegistry().makeDefault("diff_drive");
  const double sx = 2.0 + 2.0 * unit(rng), sy = 2.0 + 2.0 * unit(rng);
  std::string boxes;
  for (int b = 0; b < 12; ++b) {
    const double cx = 1.0 + 18.0 * unit(rng), cy = 1.0 + 18.0 * unit(rng);
    if (std::hypot(cx - sx, cy - sy) < 2.5) continue;
    boxes += fmt::format("    - {{type: box, center: [{}, {}], size: [{}, {}]}}\n", cx, cy, 0.5 + 2.0 * unit(rng),
                         0.5 + 2.0 * unit(rng));
  }
  const std::string world = fmt::format("environment:\n  min: [0, 0]\n  max: [20, 20]\n  obstacles:\n{}", boxes);
  const Scenario probe = parseScenario(fmt::format("name: probe\n{}robots:\n  - type: diff_drive\n    start: [{}, {}, 0]\n"
                                                   "    goal: [{}, {}, 0]\n",
                                                   world, sx, sy, sx, sy),
                                       "probe.yaml", systemRegistry());
  const StateValidityChecker checker(*system, probe.world);
  ValidityWorkspace ws;
  State x(3);
  x << sx, sy, 0.0;
  std::vector<Control> controls;
  for (int piece = 0; piece < 40; ++piece) {
    Control u(2);
    const bool turn = piece % 2 == 0;
    u << (turn ? 0.0 : 0.5 * (unit(rng) < 0.8 ? 1 : -1)), (turn ? 0.5 * (2 * unit(rng) - 1) : 0.2 * (2 * unit(rng) - 1));
    const int steps = 5 + static_cast<int>(rng() % 20);
    State end;
    if (checker.propagate(x, u, steps, end, ws) != steps) continue;
    controls.insert(controls.end(), static_cast<std::size_t>(steps), u);
    x = end;
  }
  Solution solution = solutionFromControls(probe.start, controls, *system, "random");
  solution.planner_name = "wander";
  const State& end = solution.segments.back().end;
  Scenario scenario = parseScenario(fmt::format("name: random\n{}robots:\n  - type: diff_drive\n    start: [{}, {}, 0]\n"
                                                "    goal: [{}, {}, {}]\ngoal_tolerance: {{position: 0.2, yaw: 0.3}}\n",
                                                world, sx, sy, end[0], end[1], end[2]),
                                    "random.yaml", systemRegistry());
  return {std::move(scenario), std::move(solution)};
}

// Property: over random worlds, a shortcut result always validates (every step collision-free,
// the goal reached) and is never longer; most wanders get shorter.
TEST(Shortcut, NeverCollidesAlwaysValidatesAndNeverLengthens) {
  int shortened = 0;
  const int worlds = 20;
  for (std::uint64_t seed = 1; seed <= worlds; ++seed) {
    const RandomCase c = randomCase(seed);
    ASSERT_TRUE(validateSolution(c.scenario, c.solution).valid) << seed;
    ShortcutOptions options;
    options.seed = seed;
    options.time_budget_s = 60.0;  // attempts, not time, end the search: deterministic
    const ShortcutResult result = shortcutSolution(c.scenario, c.solution, options);
    const ValidationReport check = validateSolution(c.scenario, result.solution);
    EXPECT_TRUE(check.valid) << seed << ": " << check.verdict;
    EXPECT_LE(result.solution.cost, c.solution.cost + 1e-9) << seed;
    EXPECT_FALSE(result.report.budget_exhausted);
    if (result.report.applied) {
      ++shortened;
      EXPECT_LT(result.report.path_length_after, result.report.path_length_before);
    }
  }
  EXPECT_GE(shortened, worlds * 3 / 4);
}

TEST(Shortcut, TheSameSeedGivesTheSameResult) {
  const RandomCase c = randomCase(3);
  ShortcutOptions options;
  options.seed = 9;
  options.time_budget_s = 60.0;
  const ShortcutResult first = shortcutSolution(c.scenario, c.solution, options);
  const ShortcutResult second = shortcutSolution(c.scenario, c.solution, options);
  ASSERT_TRUE(first.report.applied) << first.report.message;
  EXPECT_EQ(solutionToJson(first.solution).dump(), solutionToJson(second.solution).dump());
}

TEST(Shortcut, DiffDriveSteerLandsOnTheTargetState) {
  const auto system = systemRegistry().makeDefault("diff_drive");
  State from(3), to(3);
  from << 1.0, 2.0, 0.3;
  to << 4.0, -1.5, -2.8;
  const auto controls = system->exactSteer(from, to);
  ASSERT_TRUE(controls);
  State x = from;
  for (const Control& u : *controls) {
    EXPECT_TRUE(system->controlInBounds(u));
    x = system->step(x, u);
  }
  EXPECT_LT(system->difference(x, to).norm(), 1e-9);
}

TEST(Shortcut, OnlyDiffDriveHasAnExactSteer) {
  EXPECT_FALSE(systemRegistry().makeDefault("unicycle")->exactSteer(State::Zero(5), State::Ones(5)));
  EXPECT_FALSE(systemRegistry().makeDefault("car_with_trailer")->exactSteer(State::Zero(4), State::Ones(4)));
}

// Systems without an exact steer shortcut through optimised steers: on saved bboe solutions of
// the shipped scenes, the result validates and is never longer.
TEST(Shortcut, OptimizedSteersValidateOnTheSecondOrderUnicycleAndTheCar) {
  for (const char* name : {"unicycle", "car_with_trailer"}) {
    const std::string root = BBOE_SOURCE_DIR;
    const Scenario scenario = loadScenario(root + "/experiments/scenarios/" + name + ".yaml", systemRegistry());
    const Solution input = loadSolution(root + "/experiments/smoothing/inputs/" + name + "_seed1.json");
    ShortcutOptions options;
    options.time_budget_s = 600.0;
    options.max_optimized_attempts = 30;
    const ShortcutResult result = shortcutSolution(scenario, input, options);
    EXPECT_EQ(result.report.attempts, 30) << name;
    EXPECT_TRUE(validateSolution(scenario, result.solution).valid) << name << ": " << result.report.message;
    EXPECT_LE(result.solution.cost, input.cost + 1e-9) << name;
  }
}

}  // namespace
}  // namespace bboe
