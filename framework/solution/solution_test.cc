#include "framework/solution/solution.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include "framework/core/input_error.h"

namespace bboe {
namespace {

namespace fs = std::filesystem;

State makeState(std::initializer_list<double> values) {
  State s(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) s[i++] = v;
  return s;
}

Control makeControl(std::initializer_list<double> values) {
  Control u(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) u[i++] = v;
  return u;
}

Solution sampleSolution() {
  Solution s;
  s.scenario = "hard";
  s.system = "diff_drive";
  s.planner_name = "bboe";
  s.planner_params = {{"k_bias", 0.85}};
  s.seed = 18446744073709551615ull;  // the largest seed must survive too
  s.solved = true;
  s.time_s = 0.042;
  s.cost = 17.3;
  s.dt = 0.1;
  s.start = makeState({1.0, 1.0, 0.0});
  s.segments.push_back({makeControl({0.5, 0.1}), 1.2, makeState({1.59, 1.04, 0.12})});
  s.segments.push_back({makeControl({-0.25, 1.0 / 3.0}), 0.3, makeState({1.5, 1.1, std::numbers::pi / 7})});
  s.statistics = {{"iterations", 1234}, {"nodes", 56}};
  return s;
}

void expectSameSolution(const Solution& a, const Solution& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.system, b.system);
  EXPECT_EQ(a.planner_name, b.planner_name);
  EXPECT_EQ(a.planner_params, b.planner_params);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.solved, b.solved);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.start, b.start);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(a.segments[i].control, b.segments[i].control) << "segment " << i;
    EXPECT_EQ(a.segments[i].duration, b.segments[i].duration) << "segment " << i;
    EXPECT_EQ(a.segments[i].end, b.segments[i].end) << "segment " << i;
  }
  EXPECT_EQ(a.statistics, b.statistics);
}

// A fresh empty directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (std::string("bboe_solution_test_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

TEST(SolutionJson, RoundTripThroughTextIsBitExact) {
  Solution original = sampleSolution();
  // Awkward doubles: shortest round-trip printing must reproduce every bit.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-1e3, 1e3);
  for (int i = 0; i < 50; ++i) {
    original.segments.push_back({makeControl({any(rng), any(rng)}), 0.1 * (i + 1),
                                 makeState({any(rng), any(rng), any(rng) * 1e-300})});
  }
  original.cost = std::nextafter(17.3, 18.0);

  const std::string text = solutionToJson(original).dump();
  const Solution parsed = solutionFromJson(nlohmann::json::parse(text), "mem");
  expectSameSolution(original, parsed);
  EXPECT_EQ(solutionToJson(parsed).dump(), text);
}

TEST(SolutionJson, WritesTheDocumentedFormat) {
  const nlohmann::json j = solutionToJson(sampleSolution());
  EXPECT_EQ(j.at("format"), "bboe-solution/1");
  EXPECT_EQ(j.at("planner").at("name"), "bboe");
  EXPECT_EQ(j.at("planner").at("params").at("k_bias"), 0.85);
  EXPECT_EQ(j.at("segments").at(0).at("control"), nlohmann::json::array({0.5, 0.1}));
  EXPECT_EQ(j.at("segments").at(0).at("duration"), 1.2);
  EXPECT_EQ(j.at("start"), nlohmann::json::array({1.0, 1.0, 0.0}));
}

TEST(SolutionJson, RecordsTheTravelTimeItsSegmentsTake) {
  const Solution s = sampleSolution();
  const nlohmann::json j = solutionToJson(s);
  double total = 0.0;
  for (const Segment& segment : s.segments) total += segment.duration;
  EXPECT_DOUBLE_EQ(j.at("travel_time_s").get<double>(), total);
  EXPECT_DOUBLE_EQ(travelTime(s), total);
  const Solution parsed = solutionFromJson(j, "mem");
  ASSERT_TRUE(parsed.recorded_travel_time_s.has_value());
  EXPECT_DOUBLE_EQ(*parsed.recorded_travel_time_s, total);
  // Optional: files of other writers without it still load.
  nlohmann::json without = j;
  without.erase("travel_time_s");
  EXPECT_FALSE(solutionFromJson(without, "mem").recorded_travel_time_s.has_value());
}

// bboe-solution/1 requires format, system, dt, start and segments only; other tools' files
// that stop there are solutions to validate.
TEST(SolutionJson, OnlyFormatSystemDtStartAndSegmentsAreRequired) {
  const nlohmann::json full = solutionToJson(sampleSolution());
  nlohmann::json minimal;
  for (const char* key : {"format", "system", "dt", "start", "segments"}) minimal[key] = full.at(key);
  const Solution s = solutionFromJson(minimal, "other_tool.json");
  EXPECT_EQ(s.system, "diff_drive");
  EXPECT_TRUE(s.solved);
  EXPECT_FALSE(s.cost_recorded);
  EXPECT_FALSE(s.recorded_travel_time_s.has_value());
  EXPECT_EQ(s.segments.size(), sampleSolution().segments.size());
  EXPECT_TRUE(s.statistics.empty());
  EXPECT_TRUE(solutionFromJson(full, "ours.json").cost_recorded);
}

TEST(SolutionJson, AcceptsAnUnsolvedSolutionWithoutSegments) {
  Solution s = sampleSolution();
  s.solved = false;
  s.segments.clear();
  expectSameSolution(s, solutionFromJson(solutionToJson(s), "mem"));
}

struct MalformedCase {
  std::string name;
  std::function<void(nlohmann::json&)> corrupt;
  std::string field;  // the field the InputError must name
};

class SolutionJsonMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(SolutionJsonMalformed, ThrowsInputErrorNamingTheField) {
  nlohmann::json j = solutionToJson(sampleSolution());
  GetParam().corrupt(j);
  try {
    solutionFromJson(j, "broken.json");
    FAIL() << "accepted a malformed solution";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "broken.json");
    EXPECT_EQ(e.field(), GetParam().field) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "the message must be one line";
  }
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

INSTANTIATE_TEST_SUITE_P(
    EveryField, SolutionJsonMalformed,
    ::testing::Values(
        MalformedCase{"NotAnObject", [](nlohmann::json& j) { j = nlohmann::json::array(); }, ""},
        MalformedCase{"MissingFormat", [](nlohmann::json& j) { j.erase("format"); }, "format"},
        MalformedCase{"UnknownFormat", [](nlohmann::json& j) { j["format"] = "bboe-solution/2"; }, "format"},
        MalformedCase{"FormatNotString", [](nlohmann::json& j) { j["format"] = 1; }, "format"},
        MalformedCase{"SystemNotString", [](nlohmann::json& j) { j["system"] = nullptr; }, "system"},
        MalformedCase{"MissingSystem", [](nlohmann::json& j) { j.erase("system"); }, "system"},
        MalformedCase{"MissingDt", [](nlohmann::json& j) { j.erase("dt"); }, "dt"},
        MalformedCase{"MissingStart", [](nlohmann::json& j) { j.erase("start"); }, "start"},
        MalformedCase{"ScenarioNotString", [](nlohmann::json& j) { j["scenario"] = 3; }, "scenario"},
        MalformedCase{"PlannerNotObject", [](nlohmann::json& j) { j["planner"] = "bboe"; }, "planner"},
        MalformedCase{"PlannerParamsArray", [](nlohmann::json& j) { j["planner"]["params"] = {1, 2}; },
                      "planner.params"},
        MalformedCase{"NegativeSeed", [](nlohmann::json& j) { j["seed"] = -1; }, "seed"},
        MalformedCase{"FractionalSeed", [](nlohmann::json& j) { j["seed"] = 1.5; }, "seed"},
        MalformedCase{"SolvedNotBoolean", [](nlohmann::json& j) { j["solved"] = "yes"; }, "solved"},
        MalformedCase{"NegativeTime", [](nlohmann::json& j) { j["time_s"] = -0.5; }, "time_s"},
        MalformedCase{"CostString", [](nlohmann::json& j) { j["cost"] = "17.3"; }, "cost"},
        // nlohmann writes NaN as null, so a NaN saved to text comes back as null.
        MalformedCase{"CostNullAsWrittenForNaN", [](nlohmann::json& j) { j["cost"] = nullptr; }, "cost"},
        MalformedCase{"CostNaN", [](nlohmann::json& j) { j["cost"] = kNaN; }, "cost"},
        MalformedCase{"NegativeTravelTime", [](nlohmann::json& j) { j["travel_time_s"] = -1.0; }, "travel_time_s"},
        MalformedCase{"TravelTimeString", [](nlohmann::json& j) { j["travel_time_s"] = "8 s"; }, "travel_time_s"},
        MalformedCase{"ZeroDt", [](nlohmann::json& j) { j["dt"] = 0.0; }, "dt"},
        MalformedCase{"InfiniteDt", [](nlohmann::json& j) { j["dt"] = kInf; }, "dt"},
        MalformedCase{"EmptyStart", [](nlohmann::json& j) { j["start"] = nlohmann::json::array(); }, "start"},
        MalformedCase{"StartTooLong", [](nlohmann::json& j) { j["start"] = std::vector<double>(kMaxStateDim + 1, 0.0); },
                      "start"},
        MalformedCase{"StartEntryString", [](nlohmann::json& j) { j["start"][1] = "1"; }, "start[1]"},
        MalformedCase{"MissingSegments", [](nlohmann::json& j) { j.erase("segments"); }, "segments"},
        MalformedCase{"SegmentsObject", [](nlohmann::json& j) { j["segments"] = nlohmann::json::object(); },
                      "segments"},
        MalformedCase{"SegmentNotObject", [](nlohmann::json& j) { j["segments"][1] = 3; }, "segments[1]"},
        MalformedCase{"SegmentMissingControl", [](nlohmann::json& j) { j["segments"][0].erase("control"); },
                      "segments[0].control"},
        MalformedCase{"ControlTooLong",
                      [](nlohmann::json& j) { j["segments"][0]["control"] = std::vector<double>(kMaxControlDim + 1, 0.0); },
                      "segments[0].control"},
        MalformedCase{"ControlInfinite", [](nlohmann::json& j) { j["segments"][0]["control"][0] = kInf; },
                      "segments[0].control[0]"},
        MalformedCase{"NegativeDuration", [](nlohmann::json& j) { j["segments"][1]["duration"] = -0.1; },
                      "segments[1].duration"},
        MalformedCase{"MissingDuration", [](nlohmann::json& j) { j["segments"][1].erase("duration"); },
                      "segments[1].duration"},
        MalformedCase{"EndWrongType", [](nlohmann::json& j) { j["segments"][1]["end"] = "here"; }, "segments[1].end"},
        MalformedCase{"EndNaN", [](nlohmann::json& j) { j["segments"][1]["end"][2] = kNaN; }, "segments[1].end[2]"},
        MalformedCase{"StatisticsNotObject", [](nlohmann::json& j) { j["statistics"] = 4; }, "statistics"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) { return info.param.name; });

TEST(SolutionFile, SaveThenLoadGivesTheSameSolution) {
  TempDir dir;
  const std::string path = (dir.path() / "solution.json").string();
  saveSolution(sampleSolution(), path);
  expectSameSolution(sampleSolution(), loadSolution(path));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"solution.json"}) << "a temporary file was left behind";
}

TEST(SolutionFile, LoadingTextThatIsNotJsonNamesTheFile) {
  TempDir dir;
  const std::string path = (dir.path() / "garbage.json").string();
  std::ofstream(path) << "{\"format\": ";
  try {
    loadSolution(path);
    FAIL() << "accepted truncated JSON";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
  }
}

TEST(SolutionFile, LoadingAMissingFileThrowsInputError) {
  TempDir dir;
  EXPECT_THROW(loadSolution((dir.path() / "absent.json").string()), InputError);
}

TEST(AtomicWrite, ReplacesAnExistingFileWhole) {
  TempDir dir;
  const std::string path = (dir.path() / "out.txt").string();
  writeFileAtomically(path, "a much longer first version of the content\n");
  writeFileAtomically(path, "short\n");
  std::ifstream in(path);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "short\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicWrite, FailingWriteThrowsAndLeavesNothing) {
  TempDir dir;
  const fs::path missing = dir.path() / "no_such_directory";
  const std::string path = (missing / "out.json").string();
  try {
    saveSolution(sampleSolution(), path);
    FAIL() << "wrote into a missing directory";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
  }
  EXPECT_FALSE(fs::exists(missing));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicWrite, FailingRenameKeepsTheOldFileAndRemovesTheTemporary) {
  TempDir dir;
  // A directory where the file should go makes the final rename fail after the write succeeded.
  const fs::path target = dir.path() / "occupied";
  fs::create_directories(target / "child");
  EXPECT_THROW(writeFileAtomically(target.string(), "content"), InputError);
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"occupied"});
}

}  // namespace
}  // namespace bboe
