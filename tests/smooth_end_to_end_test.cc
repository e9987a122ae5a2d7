// `bboe plan` -> file -> `bboe smooth` (with and without --shortcut) -> `bboe validate`, as a user
// runs them, for every shipped planar scenario and the planners the README shows. A system the
// smoother cannot retime is refused with one line and exit 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "tests/child_process.h"

namespace bboe::test {
namespace {

namespace fs = std::filesystem;

const fs::path kWork = fs::path(BBOE_BINARY_DIR) / "smooth_end_to_end" / std::to_string(::getpid());
const std::string kScenarios = std::string(BBOE_SOURCE_DIR) + "/experiments/scenarios/";

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int bboe(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv = {BBOE_EXECUTABLE};
  argv.insert(argv.end(), args.begin(), args.end());
  fs::remove(log);
  return runToCompletion(argv, log.string());
}

// The line of `bboe smooth` that says what became of the path.
std::string verdictLine(const std::string& output, const std::string& prefix) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(prefix, 0) == 0) return line;
  }
  return "";
}

using PlanCase = std::tuple<std::string, std::string>;  // scenario, planner

class PlanThenSmooth : public ::testing::TestWithParam<PlanCase> {
 protected:
  void SetUp() override {
    const auto& [scenario, planner] = GetParam();
    dir_ = kWork / (scenario + "_" + planner);
    fs::create_directories(dir_);
    scenario_ = kScenarios + scenario + ".yaml";
  }
  fs::path dir_;
  std::string scenario_;
};

// Smoothed: a changed path that `bboe validate` accepts. Unchanged: the line says why, and the
// file written is the input's path. (A path that cuts an obstacle corner between its checked
// steps can leave every retiming in collision: medium, bboe, seed 1 at the d_h queue.)
void expectSmoothedOrExplained(const std::string& scenario, const fs::path& input, const fs::path& out,
                               const fs::path& log, int code, bool shortcut) {
  const std::string output = readFile(log);
  ASSERT_TRUE(code == 0 || code == 1) << output;
  ASSERT_TRUE(fs::exists(out)) << output;
  const nlohmann::json before = nlohmann::json::parse(readFile(input));
  const nlohmann::json after = nlohmann::json::parse(readFile(out));
  if (code == 0) {
    EXPECT_NE(verdictLine(output, "smoothed: "), "") << output;
    EXPECT_NE(before["segments"], after["segments"]);
  } else {
    const std::string why = verdictLine(output, "input unchanged: ");
    EXPECT_GT(why.size(), std::string("input unchanged: ").size() + 10) << output;
    EXPECT_EQ(before["segments"], after["segments"]);
  }
  if (shortcut) {
    const bool applied = verdictLine(output, "shortcuts: ") != "";
    EXPECT_TRUE(applied || verdictLine(output, "no shortcut: ") != "") << output;
  }
  const fs::path check = log.string() + ".validate";
  EXPECT_EQ(bboe({"validate", scenario, out.string()}, check), 0) << readFile(check);
}

TEST_P(PlanThenSmooth, SmoothsTheFileThePlannerWroteIntoAValidPath) {
  const std::string planner = std::get<1>(GetParam());
  const fs::path plan = dir_ / "plan.json";
  const fs::path log = dir_ / "log";
  ASSERT_EQ(bboe({"plan", scenario_, "--planner", planner, "--seed", "1", "--time-limit", "30", "--out", plan.string()}, log), 0)
      << readFile(log);
  const fs::path smoothed = dir_ / "smooth.json";
  int code = bboe({"smooth", scenario_, plan.string(), "--out", smoothed.string()}, log);
  expectSmoothedOrExplained(scenario_, plan, smoothed, log, code, false);
  const fs::path shortened = dir_ / "shortcut.json";
  code = bboe({"smooth", scenario_, plan.string(), "--out", shortened.string(), "--shortcut", "--shortcut-time", "0.05",
               "--seed", "1"},
              log);
  expectSmoothedOrExplained(scenario_, plan, shortened, log, code, true);
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScenarios, PlanThenSmooth,
    ::testing::Combine(::testing::Values("easy", "medium", "hard", "very_hard", "unicycle", "car_with_trailer"),
                       ::testing::Values("bboe", "gbrrt", "rrt")),
    [](const ::testing::TestParamInfo<PlanCase>& info) { return std::get<0>(info.param) + "_" + std::get<1>(info.param); });

// The official treaded vehicle and car declare no velocity layout: one line naming the file and
// the field, exit 2, and nothing written.
class SmoothRefuses : public ::testing::TestWithParam<std::string> {};

TEST_P(SmoothRefuses, ASystemWithoutAVelocityLayoutWithOneLineAndExitTwo) {
  const std::string scenario = kScenarios + "official/" + GetParam() + ".yaml";
  const fs::path dir = kWork / ("refuses_" + GetParam());
  fs::create_directories(dir);
  const fs::path plan = dir / "plan.json";
  const fs::path log = dir / "log";
  ASSERT_EQ(bboe({"plan", scenario, "--planner", "bboe", "--seed", "1", "--time-limit", "30", "--out", plan.string()}, log), 0)
      << readFile(log);
  const fs::path out = dir / "smooth.json";
  EXPECT_EQ(bboe({"smooth", scenario, plan.string(), "--out", out.string()}, log), 2);
  const std::string output = readFile(log);
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_NE(output.find(scenario), std::string::npos) << output;
  EXPECT_NE(output.find("robots[0].type"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(OfficialSystems, SmoothRefuses, ::testing::Values("treaded", "car_with_trailer"));

}  // namespace
}  // namespace bboe::test
