#include "framework/validation/validator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "systems/system_registry.h"

namespace bboe {
namespace {

// 10 x 10 m, one 2 x 2 m box spanning x 4..6, y 2..4. The valid route runs east along y = 1
// under the box, then turns left towards the goal at (7, 2).
constexpr const char* kScenarioYaml = R"(
name: validator_test
environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [5, 3]
      size: [2, 2]
robots:
  - type: diff_drive
    start: [1, 1, 0]
    goal: [7, 2, 0]
goal_tolerance:
  position: 0.5
)";

Control control(double v, double w) {
  Control u(2);
  u << v, w;
  return u;
}

// Builds a solution the way a planner would: ends and cost from integrating with System::step.
class SolutionBuilder {
 public:
  explicit SolutionBuilder(const Scenario& scenario) : system_(*scenario.system), state_(scenario.start) {
    solution_.scenario = scenario.name;
    solution_.system = system_.name();
    solution_.planner_name = "by_hand";
    solution_.solved = true;
    solution_.dt = system_.dt();
    solution_.start = scenario.start;
  }

  SolutionBuilder& then(const Control& u, int steps) {
    for (int k = 0; k < steps; ++k) {
      const State next = system_.step(state_, u);
      solution_.cost += system_.positionDistance(state_, next);
      state_ = next;
    }
    solution_.segments.push_back({u, steps * system_.dt(), state_});
    return *this;
  }

  Solution build() const { return solution_; }

 private:
  const System& system_;
  State state_;
  Solution solution_;
};

class ValidatorTest : public ::testing::Test {
 protected:
  ValidatorTest() : scenario_(parseScenario(kScenarioYaml, "validator_test.yaml", systemRegistry())) {}

  // 10 s straight east to (6, 1), then 3 s on a 1 m radius left arc: ends near (7.0, 1.93).
  Solution validSolution() const {
    return SolutionBuilder(scenario_).then(control(0.5, 0.0), 100).then(control(0.5, 0.5), 30).build();
  }

  ValidationReport validate(const Solution& s) const { return validateSolution(scenario_, s); }

  Scenario scenario_;
};

void expectInvalid(const ValidationReport& report, int segment, const std::string& words) {
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.failed_segment, segment) << report.verdict;
  EXPECT_NE(report.verdict.find(words), std::string::npos) << report.verdict;
  EXPECT_EQ(report.verdict.rfind("invalid: ", 0), 0u) << report.verdict;
  EXPECT_EQ(report.verdict.find('\n'), std::string::npos) << report.verdict;
}

TEST_F(ValidatorTest, AcceptsAHandBuiltSolution) {
  const ValidationReport report = validate(validSolution());
  EXPECT_TRUE(report.valid) << report.verdict;
  EXPECT_EQ(report.failed_segment, -1);
  EXPECT_EQ(report.steps, 130);
  // 5 m straight plus a 1.5 m arc; per-step chords fall short of the arc by far less than 1e-3.
  EXPECT_NEAR(report.recomputed_cost, 6.5, 1e-3);
  EXPECT_EQ(report.verdict, "valid: 2 segments, 130 steps, cost 6.50, swept between steps");
}

TEST_F(ValidatorTest, ComparesEndAnglesWrapped) {
  Solution s = validSolution();
  s.segments[1].end[2] += 2.0 * std::numbers::pi;
  EXPECT_TRUE(validate(s).valid) << validate(s).verdict;
}

TEST_F(ValidatorTest, AcceptsAnEndWithinTheTolerance) {
  Solution s = validSolution();
  s.segments[0].end[1] += 0.1 * kEndStateTolerance;
  EXPECT_TRUE(validate(s).valid) << validate(s).verdict;
}

TEST_F(ValidatorTest, CatchesATamperedControl) {
  Solution s = validSolution();
  s.segments[1].control[1] = 0.45;  // still within bounds, but the recorded end no longer follows
  expectInvalid(validate(s), 1, "recorded end");
}

TEST_F(ValidatorTest, CatchesATamperedEnd) {
  Solution s = validSolution();
  s.segments[0].end[1] += 1e-3;
  expectInvalid(validate(s), 0, "recorded end");
}

TEST_F(ValidatorTest, AFileWithoutACostHasNoCostToCheck) {
  Solution s = validSolution();
  s.cost = 0.0;
  s.cost_recorded = false;
  EXPECT_TRUE(validate(s).valid) << validate(s).verdict;
  s.cost_recorded = true;
  expectInvalid(validate(s), -1, "recorded cost");
}

TEST_F(ValidatorTest, ChecksARecordedTravelTimeAgainstTheSteps) {
  Solution s = validSolution();
  s.recorded_travel_time_s = 13.0;  // 130 steps of 0.1 s
  EXPECT_TRUE(validate(s).valid) << validate(s).verdict;
  s.recorded_travel_time_s = 12.0;
  expectInvalid(validate(s), -1, "recorded travel time 12");
}

TEST_F(ValidatorTest, CatchesASegmentThroughTheObstacle) {
  // East to x = 3.6, a tight left turn below the box, then north straight into it.
  const Solution s = SolutionBuilder(scenario_)
                         .then(control(0.5, 0.0), 52)
                         .then(control(0.25, 0.5), 30)
                         .then(control(0.5, 0.0), 40)
                         .build();
  const ValidationReport report = validate(s);
  expectInvalid(report, 2, "collision");
  EXPECT_GT(report.failed_step, 0);
  EXPECT_NE(report.verdict.find("segment 2 step " + std::to_string(report.failed_step) + ":"), std::string::npos)
      << report.verdict;
}

TEST_F(ValidatorTest, CatchesLeavingTheWorld) {
  const Solution s = SolutionBuilder(scenario_).then(control(-0.5, 0.0), 30).build();
  expectInvalid(validate(s), 0, "world boundary");
}

TEST_F(ValidatorTest, CatchesAMissedGoal) {
  const Solution s = SolutionBuilder(scenario_).then(control(0.5, 0.0), 100).build();
  expectInvalid(validate(s), 0, "not in the goal region");
}

TEST_F(ValidatorTest, CatchesAControlOutOfBounds) {
  // Consistent ends, so only the bound itself can be at fault.
  const Solution s = SolutionBuilder(scenario_).then(control(0.5, 0.0), 90).then(control(0.6, 0.5), 30).build();
  expectInvalid(validate(s), 1, "outside the bounds");
}

TEST_F(ValidatorTest, CatchesANonIntegerDuration) {
  Solution s = validSolution();
  s.segments[0].duration = 10.05;
  expectInvalid(validate(s), 0, "whole number of dt steps");
}

TEST_F(ValidatorTest, CatchesAZeroDuration) {
  Solution s = validSolution();
  s.segments[1].duration = 0.0;
  expectInvalid(validate(s), 1, "whole number of dt steps");
}

TEST_F(ValidatorTest, CatchesAWrongSystemName) {
  Solution s = validSolution();
  s.system = "unicycle";
  expectInvalid(validate(s), -1, "does not match");
}

TEST_F(ValidatorTest, CatchesAWrongStart) {
  Solution s = validSolution();
  s.start[0] += 1e-3;
  expectInvalid(validate(s), -1, "scenario start");
}

TEST_F(ValidatorTest, CatchesAWrongDt) {
  Solution s = validSolution();
  s.dt = 0.05;
  expectInvalid(validate(s), -1, "dt");
}

TEST_F(ValidatorTest, CatchesAControlOfTheWrongDimension) {
  Solution s = validSolution();
  s.segments[1].control = Control::Constant(3, 0.1);
  expectInvalid(validate(s), 1, "control has 3 components");
}

TEST_F(ValidatorTest, CatchesAWrongRecordedCost) {
  Solution s = validSolution();
  s.cost *= 1.0 + 1e-5;
  const ValidationReport report = validate(s);
  expectInvalid(report, -1, "recorded cost");
  EXPECT_NEAR(report.recomputed_cost, validSolution().cost, 1e-12);
}

TEST_F(ValidatorTest, ReportsAnUnsolvedSolutionAsInvalid) {
  Solution s = validSolution();
  s.solved = false;
  expectInvalid(validate(s), -1, "not solved");
}


// diff_drive's 0.5 x 0.25 m box turns in place at (5, 5), 0.05 rad in one 0.1 s step. Its front
// left corner runs on an arc of radius 0.28 m that bulges 8.7e-5 m beyond the chord between its
// two positions. A sliver of obstacle whose tip sits 2e-5 m inside the arc's midpoint is outside
// both boxes, so a check of the states alone (the validator before the sweep) passes the step,
// yet the body passes through the tip halfway.
TEST(ValidatorCornerClip, RefusesACornerThatClipsAnObstacleBetweenTwoCheckedSteps) {
  constexpr const char* kTurnInPlace = R"(
name: corner_clip
environment:
  min: [0, 0]
  max: [10, 10]
  obstacles: []
robots:
  - type: diff_drive
    start: [5, 5, 0]
    goal: [5, 5, 0]
goal_tolerance:
  position: 0.5
)";
  Scenario scenario = parseScenario(kTurnInPlace, "corner_clip.yaml", systemRegistry());
  const System& system = *scenario.system;
  const double radius = std::hypot(0.25, 0.125);
  const double mid = std::atan2(0.125, 0.25) + 0.025;
  const Point2 across{-std::sin(mid), std::cos(mid)};
  auto at = [&](double r, double side) {
    return Point2{5.0 + r * std::cos(mid) + side * across.x, 5.0 + r * std::sin(mid) + side * across.y};
  };
  const Polygon sliver{{at(radius - 2e-5, 0.0), at(radius + 0.05, -0.002), at(radius + 0.05, 0.002)}};
  scenario.world = World(scenario.world.bounds(), {sliver});

  const Solution solution = SolutionBuilder(scenario).then(control(0.0, 0.5), 1).build();
  Footprint footprint;
  for (const State& x : {solution.start, solution.segments[0].end}) {
    system.footprint(x, footprint);
    EXPECT_TRUE(scenario.world.isValid(footprint)) << "both checked states are clear";
  }
  system.footprint(system.stepBy(solution.start, control(0.0, 0.5), 0.5 * system.dt()), footprint);
  EXPECT_FALSE(scenario.world.isValid(footprint)) << "halfway through the step the body is in the sliver";

  const ValidationReport report = validateSolution(scenario, solution);
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.failed_segment, 0);
  EXPECT_EQ(report.failed_step, 1);
  EXPECT_NE(report.verdict.find("segment 0 step 1: collision between steps 0 and 1"), std::string::npos) << report.verdict;

  // Moved 1e-3 m further out, the sliver is clear of the whole sweep and the step passes.
  const Polygon clear{{at(radius + 1e-3, 0.0), at(radius + 0.05, -0.002), at(radius + 0.05, 0.002)}};
  scenario.world = World(scenario.world.bounds(), {clear});
  EXPECT_TRUE(validateSolution(scenario, solution).valid);
}

}  // namespace
}  // namespace bboe
