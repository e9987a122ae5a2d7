// The bboe command line as a user meets it: exit codes 0 / 1 / 2, one-line errors naming the
// file and the field, and no half-written output on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "tests/child_process.h"

namespace bboe::test {
namespace {

namespace fs = std::filesystem;

const fs::path kWork = fs::path(BBOE_BINARY_DIR) / "cli_end_to_end" / std::to_string(::getpid());
const std::string kScenarios = std::string(BBOE_SOURCE_DIR) + "/experiments/scenarios/";

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(kWork);
    fs::create_directories(kWork);
  }

  int bboe(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {BBOE_EXECUTABLE};
    argv.insert(argv.end(), args.begin(), args.end());
    fs::remove(log_);
    return runToCompletion(argv, log_.string());
  }
  std::string output() const {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = kWork / name;
    std::ofstream(path) << text;
    return path;
  }

  fs::path log_ = kWork / "cli.log";
};

TEST_F(Cli, ScenarioShowDrawsAShippedScenario) {
  const fs::path svg = kWork / "hard.svg";
  EXPECT_EQ(bboe({"scenario", "show", kScenarios + "hard.yaml", "--svg", svg.string()}), 0) << output();
  EXPECT_TRUE(fs::is_regular_file(svg));
}

TEST_F(Cli, MalformedScenarioExitsTwoNamingFileAndField) {
  const fs::path bad = write("bad_start.yaml",
                             "environment: {min: [0, 0], max: [10, 10], obstacles: []}\n"
                             "robots: [{type: diff_drive, start: [1, 1], goal: [8, 8, 0]}]\n");
  EXPECT_EQ(bboe({"scenario", "show", bad.string()}), 2);
  EXPECT_NE(output().find(bad.string()), std::string::npos) << output();
  EXPECT_NE(output().find("robots[0].start"), std::string::npos) << output();
}

TEST_F(Cli, PlanWritesAValidSolutionAndValidateAcceptsIt) {
  const fs::path solution = kWork / "easy.json";
  const fs::path svg = kWork / "easy_plan.svg";
  ASSERT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "bboe", "--seed", "3", "--time-limit", "30", "--out",
                  solution.string(), "--svg", svg.string()}),
            0)
      << output();
  EXPECT_TRUE(fs::is_regular_file(svg));
  EXPECT_EQ(bboe({"validate", kScenarios + "easy.yaml", solution.string()}), 0) << output();
  EXPECT_EQ(output().rfind("valid", 0), 0u) << output();
}

TEST_F(Cli, ValidateRejectsASolutionForAnotherScenario) {
  const fs::path solution = kWork / "easy_for_hard.json";
  ASSERT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--seed", "4", "--time-limit", "30", "--out", solution.string()}), 0);
  EXPECT_EQ(bboe({"validate", kScenarios + "hard.yaml", solution.string()}), 1) << output();
}

TEST_F(Cli, UnsolvedPlanExitsOneAndSaysSo) {
  const fs::path solution = kWork / "unsolved.json";
  EXPECT_EQ(bboe({"plan", kScenarios + "very_hard.yaml", "--seed", "1", "--max-iterations", "1", "--out", solution.string()}), 1);
  std::ifstream in(solution);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\"solved\": false"), std::string::npos) << text.str();
}

TEST_F(Cli, BadPlannerInputExitsTwoAndWritesNothing) {
  const fs::path solution = kWork / "never.json";
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "nope", "--out", solution.string()}), 2);
  EXPECT_NE(output().find("nope"), std::string::npos) << output();
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--param", "k_bias=1.5", "--out", solution.string()}), 2);
  EXPECT_NE(output().find("k_bias"), std::string::npos) << output();
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--param", "no_such_param=1", "--out", solution.string()}), 2);
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--time-limit", "nan", "--out", solution.string()}), 2);
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--time-limit", "-1", "--out", solution.string()}), 2);
  EXPECT_FALSE(fs::exists(solution));
}

TEST_F(Cli, CorruptSolutionExitsTwo) {
  const fs::path bad = write("corrupt.json", "{\"format\": \"bboe-solution/1\", \"segments\": [");
  EXPECT_EQ(bboe({"validate", kScenarios + "easy.yaml", bad.string()}), 2);
  EXPECT_NE(output().find(bad.string()), std::string::npos) << output();
}

TEST_F(Cli, BenchPrintsOneRowPerScenarioAndPlanner) {
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", "--planner", "bboe", "--planner", "rrt", "--seeds", "2"}), 0) << output();
  EXPECT_NE(output().find("| easy | bboe | 2/2 |"), std::string::npos) << output();
  EXPECT_NE(output().find("| easy | rrt | 2/2 |"), std::string::npos) << output();
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", "--planner", "nope"}), 2);
}

TEST_F(Cli, BenchTakesParametersPerPlannerAndABundleFile) {
  const fs::path bundle = kWork / "bench.bboe";
  ASSERT_EQ(bboe({"bundle", "generate", "--system", "diff_drive", "--edges", "500", "--seed", "2", "-o", bundle.string()}), 0) << output();
  // "planner:key=value" reaches that planner only: rrt has no M and must not be given it.
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", "--planner", "bboe", "--planner", "rrt", "--param", "bboe:M=5",
                  "--bundle", bundle.string(), "--seeds", "2"}),
            0)
      << output();
  EXPECT_NE(output().find("| easy | bboe | 2/2 |"), std::string::npos) << output();
  EXPECT_NE(output().find("| easy | rrt | 2/2 |"), std::string::npos) << output();
  // A parameter for every planner that one of them lacks, or a value out of range: exit 2, before any run.
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", "--planner", "bboe", "--planner", "rrt", "--param", "M=5", "--seeds", "1"}), 2);
  EXPECT_NE(output().find("M"), std::string::npos) << output();
  EXPECT_EQ(output().find("| easy |"), std::string::npos) << output();
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", "--param", "k_bias=2", "--seeds", "1"}), 2) << output();
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", "--bundle", (kWork / "missing.bboe").string(), "--seeds", "1"}), 2) << output();
  EXPECT_EQ(output().find("| scenario"), std::string::npos) << output();
  // A diff_drive bundle for a unicycle scenario: refused before the table starts.
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", kScenarios + "unicycle.yaml", "--bundle", bundle.string(), "--seeds", "1"}), 2);
  EXPECT_NE(output().find("unicycle"), std::string::npos) << output();
  EXPECT_EQ(output().find("| scenario"), std::string::npos) << output();
}

TEST_F(Cli, ListNamesEveryPlannerWithItsParameters) {
  EXPECT_EQ(bboe({"list"}), 0);
  for (const char* name : {"diff_drive", "biased_skip_n", "bidirectional", "bboe", "gbrrt", "rrt_star", "k_bias"})
    EXPECT_NE(output().find(name), std::string::npos) << name;
}

// The rough edges a new user hit (issue 15), each with the message that says what is wrong.
TEST_F(Cli, ThreadsIsAcceptedAfterTheSubcommandAsWellAsBefore) {
  const fs::path bundle = kWork / "threads.bboe";
  EXPECT_EQ(bboe({"bundle", "generate", "--system", "diff_drive", "--edges", "200", "--seed", "1", "-o", bundle.string(),
                  "--threads", "1"}),
            0)
      << output();
  EXPECT_EQ(bboe({"--threads", "1", "bundle", "generate", "--system", "diff_drive", "--edges", "200", "--seed", "1", "-o",
                  bundle.string()}),
            0)
      << output();
}

TEST_F(Cli, AnAbsurdCoordinateExitsTwoNamingTheField) {
  std::ifstream in(kScenarios + "very_hard.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("[0.3, 4.6]");
  ASSERT_NE(at, std::string::npos);
  const fs::path huge = write("huge.yaml", text.replace(at, 10, "[-1e308, 4.6]"));
  EXPECT_EQ(bboe({"scenario", "show", huge.string()}), 2);
  EXPECT_NE(output().find("huge.yaml: environment.obstacles["), std::string::npos) << output();
  EXPECT_NE(output().find("].vertices[0]: -1e+308 is beyond"), std::string::npos) << output();
}

TEST_F(Cli, BadCountsSeedsAndPathsSayWhatIsWrong) {
  EXPECT_EQ(bboe({"bundle", "generate", "--system", "diff_drive", "--edges", "0", "-o", (kWork / "zero.bboe").string()}), 2);
  EXPECT_NE(output().find("--edges: must be a whole number >= 1, got 0"), std::string::npos) << output();
  EXPECT_EQ(output().find("1797693"), std::string::npos) << output();
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--seed", "-1"}), 2);
  EXPECT_NE(output().find("--seed: must be a whole number >= 0, got -1"), std::string::npos) << output();
  EXPECT_EQ(bboe({"plan", kScenarios}), 2);
  EXPECT_NE(output().find("is a folder, not a scenario file"), std::string::npos) << output();
}

TEST_F(Cli, ParametersThatDoNothingOrRepeatAreRefused) {
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "bboe", "--param", "K=3"}), 2);
  EXPECT_NE(output().find("K: unknown parameter (known: k_bias, N, M,"), std::string::npos) << output();
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "bboe", "--param", "N=100", "--param", "N=200"}), 2);
  EXPECT_NE(output().find("N: given twice"), std::string::npos) << output();
  EXPECT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "bboe", "--param", "theta=0.2"}), 2);
  EXPECT_NE(output().find("theta: does nothing for diff_drive"), std::string::npos) << output();
  EXPECT_EQ(bboe({"bench", kScenarios + "easy.yaml", "--planner", "boe", "--param", "boe:k_bias=0.5", "--seeds", "1"}), 2) << output();
}

TEST_F(Cli, GeneratingTheDefaultBundleIsSaidOnceWithItsPath) {
  const fs::path cache = kWork / "fresh_cache";
  const char* previous = std::getenv("BBOE_CACHE_DIR");
  const std::string restore = previous ? previous : "";
  ::setenv("BBOE_CACHE_DIR", cache.c_str(), 1);
  ASSERT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "bboe", "--seed", "1"}), 0) << output();
  EXPECT_NE(output().find("generating the default bundle of diff_drive (10000 edges) into " + cache.string()), std::string::npos)
      << output();
  ASSERT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "bboe", "--seed", "2"}), 0) << output();
  EXPECT_EQ(output().find("generating the default bundle"), std::string::npos) << output();
  if (previous) ::setenv("BBOE_CACHE_DIR", restore.c_str(), 1);
  else ::unsetenv("BBOE_CACHE_DIR");
}

// Another tool's file with only bboe-solution/1's required fields validates.
TEST_F(Cli, ASolutionWithOnlyTheRequiredFieldsValidates) {
  const fs::path planned = kWork / "planned.json";
  ASSERT_EQ(bboe({"plan", kScenarios + "easy.yaml", "--planner", "rrt", "--seed", "1", "--out", planned.string()}), 0) << output();
  std::ifstream in(planned);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The writer prints one key per line at two spaces: keep the required top-level ones.
  std::string minimal = "{\n";
  bool keep = false;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  \"", 0) == 0) {
      const std::string key = line.substr(3, line.find('"', 3) - 3);
      keep = key == "format" || key == "system" || key == "dt" || key == "start" || key == "segments";
    }
    if (keep) minimal += line + "\n";
  }
  while (!minimal.empty() && (minimal.back() == '\n' || minimal.back() == ',')) minimal.pop_back();
  minimal += "\n}\n";
  const fs::path other = write("other_tool.json", minimal);
  EXPECT_EQ(bboe({"validate", kScenarios + "easy.yaml", other.string()}), 0) << output() << minimal.substr(0, 400);
  EXPECT_NE(output().find("valid:"), std::string::npos) << output();
  EXPECT_EQ(minimal.find("statistics"), std::string::npos);
}

}  // namespace
}  // namespace bboe::test

namespace bboe::test {
namespace {

// bboe_table's rank tables are cached in the bundle cache folder: a second process reads
// them (and plans exactly as the first did), and a damaged file is rebuilt, never used.
TEST_F(Cli, RankTablesAreCachedOnDiskAndRebuiltWhenDamaged) {
  const fs::path cache = kWork / "table_cache";
  fs::create_directories(cache);
  const char* previous = std::getenv("BBOE_CACHE_DIR");
  const std::string restore = previous ? previous : "";
  ::setenv("BBOE_CACHE_DIR", cache.c_str(), 1);
  const fs::path bundle = kWork / "table.bboe";
  ASSERT_EQ(bboe({"bundle", "generate", "--system", "diff_drive", "--edges", "2000", "--seed", "4", "-o", bundle.string()}), 0) << output();
  const auto plan = [&](const std::string& out) {
    return bboe({"plan", kScenarios + "easy.yaml", "--planner", "bboe_table", "--bundle", bundle.string(), "--seed", "3",
                 "--max-iterations", "20000", "--time-limit", "60", "--out", (kWork / out).string()});
  };
  ASSERT_EQ(plan("first.json"), 0) << output();
  std::vector<fs::path> tables;
  for (const auto& entry : fs::directory_iterator(cache)) {
    if (entry.path().filename().string().rfind("rank-table-", 0) == 0) tables.push_back(entry.path());
  }
  ASSERT_EQ(tables.size(), 2u);  // forward and backward
  ASSERT_EQ(plan("second.json"), 0) << output();
  // Damage one table: the planner must rebuild it and plan the same again.
  { std::fstream(tables[0], std::ios::in | std::ios::out | std::ios::binary).seekp(64).put('\x7f'); }
  ASSERT_EQ(plan("third.json"), 0) << output();
  const auto segments = [&](const std::string& name) {
    std::ifstream in(kWork / name);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    const auto begin = s.find("\"segments\"");
    return s.substr(begin, s.find("\"setup_time_s\"") - begin);  // the path; timings follow
  };
  EXPECT_EQ(segments("first.json"), segments("second.json"));
  EXPECT_EQ(segments("first.json"), segments("third.json"));
  if (previous) ::setenv("BBOE_CACHE_DIR", restore.c_str(), 1);
  else ::unsetenv("BBOE_CACHE_DIR");
}
}  // namespace
}  // namespace bboe::test
