// `bboe sweep`, `bboe export` and `bboe report` end to end, through the built executable.
#include <gtest/gtest.h>
#include <unistd.h>
#include <fmt/format.h>
#include <signal.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <thread>

#include "tests/child_process.h"

namespace bboe::test {
namespace {

namespace fs = std::filesystem;

// One folder per test process: ctest runs these tests in parallel processes, and each
// suite set-up clears its folder.
const fs::path kWork = fs::path(BBOE_BINARY_DIR) / "sweep_end_to_end" / std::to_string(::getpid());
const std::string kScenarios = std::string(BBOE_SOURCE_DIR) + "/experiments/scenarios/";

// Tiny and reproducible: the iteration budget, not the generous time limit, ends unsolved runs.
std::string tinyManifest(const std::string& name, int trials) {
  return fmt::format(
      "name: {}\n"
      "scenarios: [{}easy.yaml, {}unicycle.yaml]\n"
      "planners:\n"
      "  - {{name: bboe, params: {{k_bias: [0.75, 0.85]}}}}\n"
      "  - {{name: bboe_uni, params: {{k_bias: 0.85}}}}\n"
      "  - {{name: rrt}}\n"
      "trials: {}\n"
      "time_limit_s: 30\n"
      "max_iterations: 300\n"
      "seed: 3\n",
      name, kScenarios, kScenarios, trials);
}

fs::path writeManifest(const std::string& name, const std::string& text) {
  fs::create_directories(kWork);
  const fs::path path = kWork / (name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

int bboe(const std::vector<std::string>& args, const std::string& log = (kWork / "bboe.log").string()) {
  std::vector<std::string> argv = {BBOE_EXECUTABLE};
  argv.insert(argv.end(), args.begin(), args.end());
  return runToCompletion(argv, log);
}

// Rows of a query as text, one string per row.
std::vector<std::string> query(const fs::path& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  std::vector<std::string> rows;
  while (stmt && sqlite3_step(stmt) == SQLITE_ROW) {
    std::string row;
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
      const unsigned char* text = sqlite3_column_text(stmt, c);
      row += (c ? "|" : "") + std::string(text ? reinterpret_cast<const char*>(text) : "NULL");
    }
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

long count(const fs::path& db, const std::string& sql) { return std::stol(query(db, sql).at(0)); }

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Committed runs of a sweep that may not have created its database yet; 0 until it has.
long committedRuns(const fs::path& db_path) {
  sqlite3* db = nullptr;
  long runs = 0;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT COUNT(*) FROM runs", -1, &stmt, nullptr) == SQLITE_OK && sqlite3_step(stmt) == SQLITE_ROW) {
      runs = sqlite3_column_int64(stmt, 0);
    }
    sqlite3_finalize(stmt);
  }
  sqlite3_close(db);
  return runs;
}

class SweepEndToEnd : public ::testing::Test {
 protected:
  // One tiny sweep on two threads, shared by the tests that only read it.
  static void SetUpTestSuite() {
    // The default bundles are generated once into the build tree, not the user's cache.
    setenv("BBOE_CACHE_DIR", (fs::path(BBOE_BINARY_DIR) / "test-bundle-cache").c_str(), 1);
    fs::remove_all(kWork);
    manifest_ = writeManifest("tiny", tinyManifest("tiny", 2)).string();
    ASSERT_EQ(bboe({"--threads", "2", "sweep", manifest_, "--out", (kWork / "two_threads").string()}), 0);
  }
  static fs::path db() { return kWork / "two_threads" / "results.db"; }
  static inline std::string manifest_;
  static constexpr int kTrials = 2 * 4 * 2;  // scenarios x configurations x trials
};

TEST_F(SweepEndToEnd, DatabaseHasOmplSchemaAndOneRowPerTrial) {
  const std::vector<std::string> tables = query(db(), "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
  for (const char* table : {"experiments", "plannerConfigs", "runs", "enums", "progress"}) {
    EXPECT_NE(std::find(tables.begin(), tables.end(), table), tables.end()) << table;
  }
  std::set<std::string> columns;
  for (const std::string& row : query(db(), "SELECT name FROM pragma_table_info('runs')")) columns.insert(row);
  for (const char* column : {"experimentid", "plannerid", "time", "solved", "status", "solution_length", "graph_states", "cost",
                             "iterations", "propagation_attempts", "time_nearest_neighbour", "time_selection", "time_propagation",
                             "time_collision", "validated", "run_key"}) {
    EXPECT_EQ(columns.count(column), 1u) << column;
  }
  EXPECT_EQ(count(db(), "SELECT COUNT(*) FROM experiments"), 2);
  EXPECT_EQ(count(db(), "SELECT COUNT(*) FROM plannerConfigs"), 4);
  EXPECT_EQ(count(db(), "SELECT COUNT(*) FROM runs"), kTrials);
  EXPECT_EQ(count(db(), "SELECT COUNT(DISTINCT run_key) FROM runs"), kTrials);
  EXPECT_EQ(count(db(), "SELECT COUNT(*) FROM enums WHERE name = 'status'"), 11);
  // Every solved run was validated and kept its solution file.
  EXPECT_GT(count(db(), "SELECT COUNT(*) FROM runs WHERE solved = 1"), 0);
  EXPECT_EQ(count(db(), "SELECT COUNT(*) FROM runs WHERE solved = 1 AND validated IS NOT 1"), 0);
  for (const std::string& file : query(db(), "SELECT solution_file FROM runs WHERE solved = 1")) {
    EXPECT_TRUE(fs::is_regular_file(kWork / "two_threads" / file)) << file;
  }
}

TEST_F(SweepEndToEnd, ResultsDoNotDependOnThreadCount) {
  const fs::path one = kWork / "one_thread";
  ASSERT_EQ(bboe({"--threads", "1", "sweep", manifest_, "--out", one.string()}), 0);
  const std::string everything_but_times =
      "SELECT run_key, seed, solved, status, cost, solution_segments, graph_states, iterations, propagation_attempts, "
      "collision_checks, validated, verdict FROM runs ORDER BY run_key";
  EXPECT_EQ(query(one / "results.db", everything_but_times), query(db(), everything_but_times));
}

#ifdef BBOE_HAVE_OMPL
// OMPL seeds once per process, so the sweep runs each OMPL trial in a child process of its own.
TEST_F(SweepEndToEnd, OmplTrialsDoNotDependOnThreadCount) {
  const fs::path manifest = writeManifest("ompl", fmt::format(
      "name: ompl\nscenarios: [{}easy.yaml]\nplanners:\n  - {{name: ompl.rrt}}\n  - {{name: ompl.sst}}\n"
      "trials: 3\ntime_limit_s: 30\nseed: 4\n", kScenarios));
  const fs::path one = kWork / "ompl_one", two = kWork / "ompl_two";
  ASSERT_EQ(bboe({"--threads", "1", "sweep", manifest.string(), "--out", one.string()}), 0);
  ASSERT_EQ(bboe({"--threads", "2", "sweep", manifest.string(), "--out", two.string()}), 0);
  const std::string everything_but_times =
      "SELECT run_key, seed, solved, status, cost, solution_segments, graph_states, validated FROM runs ORDER BY run_key";
  const std::vector<std::string> rows = query(one / "results.db", everything_but_times);
  EXPECT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows, query(two / "results.db", everything_but_times));
  EXPECT_EQ(count(one / "results.db", "SELECT COUNT(*) FROM runs WHERE solved = 1 AND validated = 1"), 6);
}
#endif

TEST_F(SweepEndToEnd, SmoothRecordsTheSmoothingColumnsOfEverySolvedTrial) {
  const fs::path manifest = writeManifest("smooth", fmt::format(
      "name: smooth\nscenarios: [{}easy.yaml]\nplanners:\n  - {{name: bboe}}\n"
      "trials: 2\ntime_limit_s: 30\nseed: 5\nsmooth: true\n", kScenarios));
  const fs::path out = kWork / "smooth";
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", out.string()}), 0);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs WHERE solved = 1"), 2);
  // Both smoothed (bboe's easy paths always are), every column filled.
  EXPECT_EQ(count(out / "results.db",
                  "SELECT COUNT(*) FROM runs WHERE travel_time_before > 0 AND travel_time_after > 0 AND "
                  "path_length_after > 0 AND max_acceleration_after >= 0 AND smoothing_solve_time >= 0 AND smoothed = 1"),
            2);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs WHERE smoothed = 1 AND max_acceleration_after > 0.25 + 1e-9"), 0);
  // Every solution's travel time, and the exact time-optimal one beneath the smoothed result's.
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs WHERE travel_time = travel_time_before"), 2);
  EXPECT_EQ(count(out / "results.db",
                  "SELECT COUNT(*) FROM runs WHERE smoothed = 1 AND time_optimal_travel_time > 0 AND "
                  "time_optimal_travel_time <= travel_time_after AND shortcut_length IS NULL"),
            count(out / "results.db", "SELECT COUNT(*) FROM runs WHERE smoothed = 1"));
}

TEST_F(SweepEndToEnd, SmoothWithShortcutsRecordsTheShortenedLength) {
  const fs::path manifest = writeManifest("shortcut", fmt::format(
      "name: shortcut\nscenarios: [{}easy.yaml]\nplanners:\n  - {{name: bboe}}\n"
      "trials: 2\ntime_limit_s: 30\nseed: 5\nsmooth: {{shortcut: true, shortcut_time: 5}}\n", kScenarios));
  const fs::path out = kWork / "shortcut";
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", out.string()}), 0);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs WHERE solved = 1"), 2);
  // bboe's wandering paths on easy always shorten (20 of 20 saved ones did, by 22 % median).
  EXPECT_EQ(count(out / "results.db",
                  "SELECT COUNT(*) FROM runs WHERE shortcut_length > 0 AND shortcut_length < solution_length"),
            2);
}

// The official Db-RRT-C counts a success when its trees meet; the database keeps that moment
// beside the validated solution's, and leaves it NULL for searches that never connect trees.
TEST_F(SweepEndToEnd, ConnectingSearchesRecordWhenTheirTreesFirstMet) {
  const fs::path manifest = writeManifest("connect", fmt::format(
      "name: connect\nscenarios: [{}easy.yaml]\nplanners:\n  - {{name: db_rrt_c}}\n  - {{name: gbrrt}}\n"
      "trials: 2\ntime_limit_s: 30\nseed: 3\n", kScenarios));
  const fs::path out = kWork / "connect";
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", out.string()}), 0);
  const fs::path results = out / "results.db";
  EXPECT_EQ(count(results, "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name = 'db_rrt_c' "
                           "AND r.solved = 1 AND r.time_to_first_connection > 0 AND "
                           "r.time_to_first_connection <= r.time_to_first_solution"),
            2);
  EXPECT_EQ(count(results, "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name = 'gbrrt' "
                           "AND r.time_to_first_connection IS NULL"),
            2);
}

TEST_F(SweepEndToEnd, RerunningAFinishedSweepRunsNothing) {
  ASSERT_EQ(bboe({"sweep", manifest_, "--out", (kWork / "two_threads").string()}), 0);
  EXPECT_EQ(count(db(), "SELECT COUNT(*) FROM runs"), kTrials);
}

TEST_F(SweepEndToEnd, ADifferentManifestIsRefused) {
  const fs::path other = writeManifest("other", tinyManifest("other", 3));
  EXPECT_EQ(bboe({"sweep", other.string(), "--out", (kWork / "two_threads").string()}), 2);
  EXPECT_EQ(count(db(), "SELECT COUNT(*) FROM runs"), kTrials);
}

TEST_F(SweepEndToEnd, AParameterThatDoesNothingForAScenarioStopsTheSweepBeforeAnyTrial) {
  const fs::path manifest = writeManifest("theta", fmt::format(
      "name: theta\nscenarios: [{}unicycle.yaml, {}easy.yaml]\nplanners:\n  - {{name: bboe, params: {{theta: 0.2}}}}\n"
      "trials: 2\ntime_limit_s: 30\nseed: 5\n", kScenarios, kScenarios));
  const fs::path log = kWork / "theta.log";
  EXPECT_EQ(bboe({"sweep", manifest.string(), "--out", (kWork / "theta").string()}, log.string()), 2);
  EXPECT_NE(readFile(log).find("theta: does nothing for diff_drive"), std::string::npos) << readFile(log);
  EXPECT_FALSE(fs::exists(kWork / "theta" / "results.db"));
}

TEST_F(SweepEndToEnd, AMalformedManifestExitsWithTwo) {
  const fs::path bad = writeManifest("bad", "name: bad\nscenarios: []\n");
  EXPECT_EQ(bboe({"sweep", bad.string(), "--out", (kWork / "bad").string()}), 2);
}

TEST_F(SweepEndToEnd, KilledSweepResumesWithExactlyTheManifestsTrials) {
  const fs::path out = kWork / "killed";
  const fs::path manifest = writeManifest("long", tinyManifest("long", 4));
  const int total = 2 * 4 * 4;
  {
    ChildProcess sweep({BBOE_EXECUTABLE, "--threads", "1", "sweep", manifest.string(), "--out", out.string()},
                       (kWork / "killed.log").string());
    // Kill it once some, but not all, trials are committed.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (committedRuns(out / "results.db") < 3) {
      ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "the sweep committed nothing; see killed.log";
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    sweep.kill(SIGKILL);
    EXPECT_EQ(sweep.wait(), -SIGKILL);
  }
  const long before = count(out / "results.db", "SELECT COUNT(*) FROM runs");
  ASSERT_LT(before, total) << "the sweep finished before it could be killed; make it longer";
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", out.string()}), 0);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs"), total);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(DISTINCT run_key) FROM runs"), total);
}

// Four shards run one after another, merged: the same outcomes as the local sweep.
TEST_F(SweepEndToEnd, ShardsMergeIntoTheLocalSweepsResults) {
  const fs::path out = kWork / "sharded";
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(bboe({"--threads", "1", "sweep", manifest_, "--out", out.string(), "--shard", fmt::format("{}/4", i)}), 0);
    // 16 trials of equal budget: four each.
    EXPECT_EQ(count(out / "shards" / fmt::format("{}.db", i), "SELECT COUNT(*) FROM bboe_shard_trials"), 4);
    EXPECT_EQ(count(out / "shards" / fmt::format("{}.db", i), "SELECT COUNT(*) FROM runs"), 4);
  }
  ASSERT_EQ(bboe({"merge", out.string()}), 0);
  const std::string outcomes =
      "SELECT r.run_key, r.seed, r.solved, r.status, r.cost, r.solution_segments, r.graph_states, r.iterations, "
      "r.propagation_attempts, r.collision_checks, r.validated, r.verdict, r.solution_file, r.travel_time, e.name, p.name "
      "FROM runs r JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid ORDER BY r.run_key";
  const std::vector<std::string> merged = query(out / "results.db", outcomes);
  EXPECT_EQ(merged.size(), static_cast<std::size_t>(kTrials));
  EXPECT_EQ(merged, query(db(), outcomes));
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(DISTINCT id) FROM runs"), kTrials);
  EXPECT_EQ(query(out / "results.db", "SELECT value FROM bboe_sweep WHERE key = 'manifest_hash'"),
            query(db(), "SELECT value FROM bboe_sweep WHERE key = 'manifest_hash'"));
  // Idempotent: merging again adds nothing and changes nothing.
  const fs::path log = kWork / "merge_again.log";
  ASSERT_EQ(bboe({"merge", out.string()}, log.string()), 0);
  EXPECT_NE(readFile(log).find(fmt::format("{} runs (0 new)", kTrials)), std::string::npos) << readFile(log);
  EXPECT_EQ(query(out / "results.db", outcomes), merged);
}

TEST_F(SweepEndToEnd, MergeNamesMissingShardsAndRefusesAnotherManifestsShard) {
  const fs::path out = kWork / "partial";
  for (int i : {0, 2}) {
    ASSERT_EQ(bboe({"sweep", manifest_, "--out", out.string(), "--shard", fmt::format("{}/4", i)}), 0);
  }
  const fs::path log = kWork / "partial_merge.log";
  EXPECT_EQ(bboe({"merge", out.string()}, log.string()), 1);
  EXPECT_NE(readFile(log).find("missing shards: 1,3"), std::string::npos) << readFile(log);
  EXPECT_NE(readFile(log).find("--only 1,3"), std::string::npos) << readFile(log);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs"), kTrials / 2);

  const fs::path other = writeManifest("other", tinyManifest("other", 1));
  const fs::path foreign = kWork / "foreign";
  ASSERT_EQ(bboe({"sweep", other.string(), "--out", foreign.string(), "--shard", "1/4"}), 0);
  fs::copy_file(foreign / "shards" / "1.db", out / "shards" / "1.db");
  const fs::path refused = kWork / "refused_merge.log";
  EXPECT_EQ(bboe({"merge", out.string()}, refused.string()), 2);
  const std::string message = readFile(refused);
  EXPECT_NE(message.find("1.db"), std::string::npos) << message;
  EXPECT_NE(message.find("manifest"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs"), kTrials / 2);  // nothing merged from it
}

TEST_F(SweepEndToEnd, AShardRefusesAnotherShardsDatabase) {
  const fs::path out = kWork / "shard_clash";
  ASSERT_EQ(bboe({"sweep", manifest_, "--out", out.string(), "--shard", "1/4"}), 0);
  fs::rename(out / "shards" / "1.db", out / "shards" / "2.db");
  EXPECT_EQ(bboe({"sweep", manifest_, "--out", out.string(), "--shard", "2/4"}), 2);
  EXPECT_EQ(bboe({"sweep", manifest_, "--out", out.string(), "--shard", "4/4"}), 2);
}

TEST_F(SweepEndToEnd, AKilledShardResumesWithoutLosingOrRepeatingATrial) {
  const fs::path out = kWork / "killed_shard";
  const fs::path manifest = writeManifest("long_shard", tinyManifest("long_shard", 4));
  const fs::path shard = out / "shards" / "1.db";
  {
    ChildProcess sweep({BBOE_EXECUTABLE, "--threads", "1", "sweep", manifest.string(), "--out", out.string(), "--shard", "1/2"},
                       (kWork / "killed_shard.log").string());
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (committedRuns(shard) < 3) {
      ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "the shard committed nothing; see killed_shard.log";
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    sweep.kill(SIGKILL);
    EXPECT_EQ(sweep.wait(), -SIGKILL);
  }
  const std::vector<std::string> committed = query(shard, "SELECT run_key, seed, cost, verdict FROM runs ORDER BY run_key");
  const long planned = count(shard, "SELECT COUNT(*) FROM bboe_shard_trials");
  ASSERT_EQ(planned, 2 * 4 * 4 / 2);
  ASSERT_LT(static_cast<long>(committed.size()), planned) << "the shard finished before it could be killed";
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", out.string(), "--shard", "1/2"}), 0);
  EXPECT_EQ(count(shard, "SELECT COUNT(*) FROM runs"), planned);
  EXPECT_EQ(count(shard, "SELECT COUNT(DISTINCT run_key) FROM runs"), planned);
  EXPECT_EQ(count(shard, "SELECT COUNT(*) FROM runs WHERE run_key NOT IN (SELECT key FROM bboe_shard_trials)"), 0);
  // What was committed before the kill is still there, unchanged.
  const std::vector<std::string> after = query(shard, "SELECT run_key, seed, cost, verdict FROM runs ORDER BY run_key");
  for (const std::string& row : committed) EXPECT_NE(std::find(after.begin(), after.end(), row), after.end()) << row;
}

// Twenty SIGKILLs at random moments (fixed seed), then a run to the end: every trial once,
// every solved run with its file, and a database SQLite finds intact.
TEST_F(SweepEndToEnd, TwentyKillsAtRandomMomentsLoseAndRepeatNothing) {
  const fs::path out = kWork / "twenty_kills";
  const fs::path manifest = writeManifest("kills", tinyManifest("kills", 60));
  const long total = 2 * 4 * 60;
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> delay_ms(5, 60);
  int interrupted = 0;
  // Until twenty kills have landed mid-sweep (a kill after the end interrupts nothing).
  for (int attempt = 0; interrupted < 20 && attempt < 60; ++attempt) {
    ChildProcess sweep({BBOE_EXECUTABLE, "--threads", "2", "sweep", manifest.string(), "--out", out.string()},
                       (kWork / "twenty_kills.log").string());
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    sweep.kill(SIGKILL);
    if (sweep.wait() == -SIGKILL) ++interrupted;
  }
  ASSERT_EQ(interrupted, 20) << "the sweep ended before twenty kills landed; make the manifest longer";
  ASSERT_LT(committedRuns(out / "results.db"), total);
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", out.string()}), 0);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(*) FROM runs"), total);
  EXPECT_EQ(count(out / "results.db", "SELECT COUNT(DISTINCT run_key) FROM runs"), total);
  EXPECT_EQ(query(out / "results.db", "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
  for (const std::string& file : query(out / "results.db", "SELECT solution_file FROM runs WHERE solved = 1")) {
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  }
  // The outcomes are those of an uninterrupted sweep.
  const fs::path clean = kWork / "no_kills";
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", clean.string()}), 0);
  const std::string outcomes = "SELECT run_key, seed, solved, status, cost, iterations, verdict FROM runs ORDER BY run_key";
  EXPECT_EQ(query(out / "results.db", outcomes), query(clean / "results.db", outcomes));
}

// An output folder that cannot be written: one line, exit 2, and what was committed stays.
TEST_F(SweepEndToEnd, AnUnwritableOutputFolderExitsTwoAndKeepsWhatWasCommitted) {
  const fs::path file = kWork / "a_regular_file";
  std::ofstream(file) << "not a folder\n";
  const fs::path log = kWork / "unwritable.log";
  EXPECT_EQ(bboe({"sweep", manifest_, "--out", (file / "results").string()}, log.string()), 2);
  const std::string first_message = readFile(log);
  EXPECT_NE(first_message.find("cannot create the folder"), std::string::npos) << first_message;
  EXPECT_EQ(std::count(first_message.begin(), first_message.end(), '\n'), 1) << first_message;

  // A sweep interrupted after a few trials, whose solutions folder then turns into a file.
  const fs::path out = kWork / "unwritable_solutions";
  const fs::path manifest = writeManifest("unwritable", tinyManifest("unwritable", 4));
  {
    ChildProcess sweep({BBOE_EXECUTABLE, "--threads", "1", "sweep", manifest.string(), "--out", out.string()},
                       (kWork / "unwritable_first.log").string());
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (committedRuns(out / "results.db") < 3) {
      ASSERT_LT(std::chrono::steady_clock::now(), give_up);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    sweep.kill(SIGKILL);
    sweep.wait();
  }
  const std::string rows = "SELECT run_key, seed, cost, verdict, solution_file FROM runs ORDER BY run_key";
  const std::vector<std::string> committed = query(out / "results.db", rows);
  ASSERT_LT(committed.size(), 32u);
  fs::rename(out / "solutions", out / "solutions.moved");
  std::ofstream(out / "solutions") << "not a folder\n";
  const fs::path second = kWork / "unwritable_second.log";
  EXPECT_EQ(bboe({"sweep", manifest.string(), "--out", out.string()}, second.string()), 2);
  const std::string second_message = readFile(second);
  EXPECT_EQ(std::count(second_message.begin(), second_message.end(), '\n'), 1) << second_message;
  EXPECT_EQ(query(out / "results.db", rows), committed);
  EXPECT_EQ(query(out / "results.db", "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
}

TEST_F(SweepEndToEnd, ExportWritesOneOmplLogPerScenario) {
  ASSERT_EQ(bboe({"export", (kWork / "two_threads").string(), "--ompl-log", (kWork / "tiny.log").string()}), 0);
  for (const char* scenario : {"easy", "unicycle"}) {
    std::ifstream in(kWork / fmt::format("tiny_{}.log", scenario));
    std::string first, second;
    std::getline(in, first);
    std::getline(in, second);
    EXPECT_EQ(first, "BBoE version 0.1.0");
    EXPECT_EQ(second, fmt::format("Experiment {}", scenario));
  }
}

TEST_F(SweepEndToEnd, ReportDrawsEveryFigureForTheDataPresent) {
  const fs::path out = kWork / "report";
  ASSERT_EQ(bboe({"report", (kWork / "two_threads").string(), "--out", out.string()}), 0);
  for (const char* file : {"fig5_time_success.png", "fig5_cost.png", "fig6_unicycle_car.png", "fig7_ablation_time_success.png",
                           "fig7_ablation_cost.png", "tables.md", "tables.tex", "summary.md"}) {
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
    EXPECT_GT(fs::file_size(out / file), 0u) << file;
  }
  for (const char* group : {"easy", "unicycle"}) {
    for (const char* kind : {"success", "distributions"}) {
      EXPECT_GT(fs::file_size(out / fmt::format("{}_{}.png", kind, group)), 0u) << kind << " " << group;
    }
  }
  std::ifstream in(out / "summary.md");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Two trials per arm: below the stated minimum, so nothing is confirmed from them.
  EXPECT_EQ(summary.find("**confirmed**"), std::string::npos);
  EXPECT_NE(summary.find("inconclusive"), std::string::npos);
}

// A manifest without the paper's planner set still gets its figures: success against time and
// the distributions, per scenario.
TEST_F(SweepEndToEnd, ReportDrawsFiguresForAnyManifest) {
  const fs::path manifest = writeManifest(
      "pair", fmt::format("name: pair\nscenarios: [{}easy.yaml]\nplanners:\n  - {{name: bboe_uni, params: {{k_bias: 0.85}}}}\n"
                          "  - {{name: gbrrt}}\ntrials: 2\ntime_limit_s: 30\nmax_iterations: 300\nseed: 5\n",
                          kScenarios));
  ASSERT_EQ(bboe({"sweep", manifest.string(), "--out", (kWork / "pair").string()}), 0);
  const fs::path out = kWork / "pair_report";
  ASSERT_EQ(bboe({"report", (kWork / "pair").string(), "--out", out.string()}), 0);
  for (const char* file : {"success_easy.png", "distributions_easy.png", "summary.md", "tables.md"}) {
    EXPECT_GT(fs::file_size(out / file), 0u) << file;
  }
}

}  // namespace
}  // namespace bboe::test
