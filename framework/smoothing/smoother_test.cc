#include "framework/smoothing/smoother.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "framework/smoothing/velocity_layout.h"
#include "framework/validation/validator.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

using Move = std::pair<Control, int>;  // a constant control held for whole steps

Control control(double a, double b) {
  Control u(2);
  u << a, b;
  return u;
}

State state(std::initializer_list<double> values) {
  State x(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (double v : values) x[i++] = v;
  return x;
}

// A planner-like solution: ends and cost from integrating with System::step.
Solution integrateMoves(const System& system, const State& start, const std::vector<Move>& moves) {
  Solution s;
  s.scenario = "smoother_test";
  s.system = system.name();
  s.planner_name = "by_hand";
  s.solved = true;
  s.dt = system.dt();
  s.start = start;
  State x = start;
  for (const auto& [u, steps] : moves) {
    for (int k = 0; k < steps; ++k) {
      const State next = system.step(x, u);
      s.cost += system.positionDistance(x, next);
      x = next;
    }
    s.segments.push_back({u, steps * system.dt(), x});
  }
  return s;
}

std::string numbers(const State& x) { return fmt::format("[{}]", fmt::join(x.begin(), x.end(), ", ")); }

// 20 x 20 m with one box well off the route; the goal is where the moves end.
struct Case {
  Scenario scenario;
  Solution solution;
};

Case makeCase(const std::string& system_name, const State& start, const std::vector<Move>& moves) {
  const auto system = systemRegistry().makeDefault(system_name);
  Solution solution = integrateMoves(*system, start, moves);
  const std::string yaml = fmt::format(R"(
name: smoother_test
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {{type: box, center: [15, 15], size: [2, 2]}}
robots:
  - type: {}
    start: {}
    goal: {}
goal_tolerance: {{position: 0.3}}
)",
                                       system_name, numbers(start), numbers(solution.segments.back().end));
  return {parseScenario(yaml, "smoother_test.yaml", systemRegistry()), std::move(solution)};
}

// Forward, a left arc, a point turn back, forward again: every junction jumps in v or w.
Case diffDriveCase() {
  return makeCase("diff_drive", state({2, 2, 0}),
                  {{control(0.5, 0.0), 20}, {control(0.5, 0.5), 15}, {control(0.0, -0.5), 10},
                   {control(0.3, 0.0), 12}, {control(0.5, -0.2), 8}});
}

// Speeds up, turns while cruising, slows down: the unicycle's velocities are state components.
Case unicycleCase() {
  return makeCase("unicycle", state({2, 2, 0, 0, 0}),
                  {{control(0.25, 0.0), 16}, {control(0.0, 0.25), 8}, {control(0.0, -0.25), 8},
                   {control(-0.1, 0.0), 10}});
}

// Forward with steering changes, then a short reverse: v changes sign at one junction.
Case carCase() {
  return makeCase("car_with_trailer", state({3, 3, 0, 0}),
                  {{control(0.5, 0.0), 15}, {control(0.5, 0.4), 10}, {control(0.4, -0.3), 10},
                   {control(-0.1, 0.0), 6}});
}

void expectFollowable(const Case& c) {
  const SmoothingResult result = smoothSolution(c.scenario, c.solution);
  ASSERT_TRUE(result.report.smoothed) << result.report.message;
  const System& system = *c.scenario.system;
  const ValidationReport check = validateSolution(c.scenario, result.solution);
  EXPECT_TRUE(check.valid) << check.verdict;

  const VelocityLayout layout = velocityLayout(system);
  const std::vector<double> peaks = peakAccelerations(system, layout, result.solution);
  for (std::size_t ch = 0; ch < layout.channels.size(); ++ch) {
    EXPECT_LE(peaks[ch], layout.channels[ch].max_acceleration * (1 + 1e-9)) << layout.channels[ch].name;
  }
  // Every velocity within its bounds, and the robot still before the first step and after the last.
  const std::vector<std::vector<double>> history = velocityHistory(system, layout, result.solution);
  for (const std::vector<double>& v : history) {
    for (std::size_t ch = 0; ch < v.size(); ++ch) {
      EXPECT_GE(v[ch], layout.channels[ch].lower);
      EXPECT_LE(v[ch], layout.channels[ch].upper);
    }
  }
  for (double v : history.front()) EXPECT_NEAR(v, 0.0, 1e-9);
  for (double v : history.back()) EXPECT_NEAR(v, 0.0, 1e-9);
  // The raw input jumps to full speed in one step; the smoothed one must not.
  EXPECT_GT(result.report.peak_acceleration_before[0], result.report.peak_acceleration_after[0]);
}

TEST(SmootherTest, DiffDriveResultIsValidWithinLimitsAndAtRestAtBothEnds) { expectFollowable(diffDriveCase()); }

TEST(SmootherTest, UnicycleResultIsValidWithinLimitsAndAtRestAtBothEnds) { expectFollowable(unicycleCase()); }

TEST(SmootherTest, CarResultIsValidWithinLimitsAndAtRestAtBothEnds) { expectFollowable(carCase()); }

TEST(SmootherTest, FirstOrderControlsStayAtOneStepOfAccelerationFromRest) {
  const Case c = diffDriveCase();
  const SmoothingResult result = smoothSolution(c.scenario, c.solution);
  ASSERT_TRUE(result.report.smoothed) << result.report.message;
  const double one_step = c.scenario.system->description().max_acceleration * c.scenario.system->dt();
  EXPECT_LE(std::abs(result.solution.segments.front().control[0]), one_step * (1 + 1e-9));
  EXPECT_LE(std::abs(result.solution.segments.back().control[0]), one_step * (1 + 1e-9));
}

TEST(SmootherTest, SameInputGivesTheSameOutput) {
  const Case c = diffDriveCase();
  const SmoothingResult first = smoothSolution(c.scenario, c.solution);
  const SmoothingResult second = smoothSolution(c.scenario, c.solution);
  ASSERT_TRUE(first.report.smoothed) << first.report.message;
  EXPECT_EQ(solutionToJson(first.solution).dump(), solutionToJson(second.solution).dump());
}

TEST(SmootherTest, InvalidInputIsReturnedUnchanged) {
  Case c = diffDriveCase();
  c.solution.segments.back().end[0] += 1.0;
  const SmoothingResult result = smoothSolution(c.scenario, c.solution);
  EXPECT_FALSE(result.report.smoothed);
  EXPECT_EQ(solutionToJson(result.solution).dump(), solutionToJson(c.solution).dump());
}

// A file written by a planner records its travel time and a sweep's verdict; read back, it
// smooths (with and without shortcuts) into a path that validates, carrying neither stale figure.
TEST(SmootherTest, ASolutionReadFromItsFileSmoothsAndValidates) {
  const Case c = diffDriveCase();
  nlohmann::json written = solutionToJson(c.solution);
  written["statistics"]["validated"] = true;
  const Solution read = solutionFromJson(written, "written.json");
  ASSERT_TRUE(read.recorded_travel_time_s.has_value());
  for (const bool shortcut : {false, true}) {
    SmoothingOptions options;
    options.shortcut = shortcut;
    const SmoothingResult result = smoothSolution(c.scenario, read, options);
    ASSERT_TRUE(result.report.smoothed) << result.report.message;
    EXPECT_FALSE(result.solution.recorded_travel_time_s.has_value());
    EXPECT_FALSE(result.solution.statistics.contains("validated"));
    EXPECT_TRUE(result.solution.statistics.contains("smoothing"));
    const Solution reread = solutionFromJson(solutionToJson(result.solution), "smoothed.json");
    const ValidationReport check = validateSolution(c.scenario, reread);
    EXPECT_TRUE(check.valid) << check.verdict;
    EXPECT_NEAR(*reread.recorded_travel_time_s, travelTime(result.solution), 1e-9);
  }
}

// A robot that may not accelerate at all cannot follow a path that moves.
TEST(SmootherTest, FallsBackOnAPathTheRobotCannotFollow) {
  Case c = diffDriveCase();
  const std::filesystem::path model = std::filesystem::temp_directory_path() / "smoother_test_no_acceleration.yaml";
  std::ofstream(model) << "max_acc_abs: 0\nmax_angular_acc: 0\n";
  c.scenario.system = systemRegistry().makeFromModelFile("diff_drive", model.string());
  const SmoothingResult result = smoothSolution(c.scenario, c.solution);
  EXPECT_FALSE(result.report.smoothed);
  EXPECT_EQ(solutionToJson(result.solution).dump(), solutionToJson(c.solution).dump());
  EXPECT_TRUE(validateSolution(c.scenario, result.solution).valid);
}

}  // namespace
}  // namespace bboe
