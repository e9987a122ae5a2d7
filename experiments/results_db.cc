#include "experiments/results_db.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>

#include "framework/core/directories.h"
#include "framework/core/input_error.h"

namespace bboe {
namespace {

// OMPL's tables as ompl_benchmark_statistics.py creates them; the run properties OMPL planners
// report (time, solved, status, solution_length, ...) and ours are columns of `runs`.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS experiments
  (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, timelimit REAL, memorylimit REAL,
   runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed INTEGER, setup TEXT);
CREATE TABLE IF NOT EXISTS plannerConfigs
  (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE IF NOT EXISTS enums
  (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
CREATE TABLE IF NOT EXISTS runs
  (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
   time REAL, solved BOOLEAN, status INTEGER, approximate_solution BOOLEAN, correct_solution BOOLEAN,
   solution_length REAL, solution_segments INTEGER, graph_states INTEGER,
   run_key TEXT NOT NULL UNIQUE, trial INTEGER, seed VARCHAR(24), time_to_first_solution REAL, cost REAL,
   iterations INTEGER, propagation_attempts INTEGER, collision_checks INTEGER,
   forward_tree_size INTEGER, reverse_tree_size INTEGER,
   time_nearest_neighbour REAL, time_selection REAL, time_propagation REAL, time_collision REAL,
   validated BOOLEAN, verdict TEXT, solution_file TEXT,
   travel_time_before REAL, travel_time_after REAL, path_length_before REAL, path_length_after REAL,
   max_acceleration_before REAL, max_acceleration_after REAL, smoothing_solve_time REAL, smoothed BOOLEAN,
   setup_time REAL, travel_time REAL, time_optimal_travel_time REAL, shortcut_length REAL,
   time_to_first_connection REAL,
   FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
   FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS progress
  (runid INTEGER, time REAL, best_cost REAL, PRIMARY KEY (runid, time),
   FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS bboe_sweep (key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE IF NOT EXISTS bboe_shard_trials (key TEXT PRIMARY KEY);
)sql";

std::string hostName() {
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  return name;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

std::string nowText() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  return text;
}

std::optional<double> unlessNegative(double value) { return value < 0.0 ? std::nullopt : std::optional<double>(value); }

}  // namespace

ResultsDatabase::ResultsDatabase(const std::string& dir, const std::optional<ShardSpec>& shard)
    : shard_(shard),
      connection_((createDirectories(shard ? std::filesystem::path(dir) / "shards" : std::filesystem::path(dir)),
                   shard ? (std::filesystem::path(dir) / "shards" / fmt::format("{}.db", shard->index)).string()
                         : (std::filesystem::path(dir) / "results.db").string()),
                  SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX) {
  connection_.execute("PRAGMA journal_mode=WAL");
  // FULL: a committed trial survives even a power cut, not only a killed process.
  connection_.execute("PRAGMA synchronous=FULL");
  connection_.execute("PRAGMA foreign_keys=ON");
  createSchema();
}

void ResultsDatabase::createSchema() {
  SqliteTransaction transaction(connection_);
  connection_.execute(kSchema);
  // Databases written before these columns existed gain them, so their sweeps resume.
  std::set<std::string> columns;
  for (SqliteStatement info = connection_.prepare("PRAGMA table_info(runs)"); info.step();) columns.insert(info.text(1));
  for (const char* late : {"setup_time", "travel_time", "time_optimal_travel_time", "shortcut_length", "time_to_first_connection"}) {
    if (columns.count(late) == 0) connection_.execute(fmt::format("ALTER TABLE runs ADD COLUMN {} REAL", late));
  }
  SqliteStatement insert = connection_.prepare("INSERT OR IGNORE INTO enums (name, value, description) VALUES ('status', ?, ?)");
  for (std::size_t v = 0; v < kRunStatusNames.size(); ++v) {
    insert.bind(1, static_cast<std::int64_t>(v)).bind(2, std::string(kRunStatusNames[v])).run();
  }
  transaction.commit();
}

std::string sweepRecord(SqliteConnection& db, const std::string& key) {
  SqliteStatement query = db.prepare("SELECT value FROM bboe_sweep WHERE key = ?");
  query.bind(1, key);
  return query.step() ? query.text(0) : "";
}

void ResultsDatabase::bindManifest(const Manifest& manifest, const std::vector<TrialSpec>& planned) {
  const std::string hash = fmt::format("{:016x}", manifest.hash());
  const std::string stored_hash = sweepRecord(connection_, "manifest_hash");
  if (stored_hash.empty()) {
    insertSetup(manifest, planned);
  } else if (stored_hash != hash) {
    const std::string other = sweepRecord(connection_, "manifest_name");
    throw InputError(path(), "manifest",
                     fmt::format("holds the results of manifest '{}' (hash {}), not of {} ('{}', hash {}); use another --out folder",
                                 other.empty() ? "?" : other, stored_hash, manifest.source, manifest.name, hash));
  }
  if (shard_) {
    const std::string mine = fmt::format("{}/{}", shard_->index, shard_->count);
    const std::string stored = sweepRecord(connection_, "shard");
    const std::string recorded = stored.empty() ? "(none)" : stored;
    if (recorded != mine) {
      throw InputError(path(), "shard", fmt::format("holds shard {} of this manifest, not {}; use another --out folder",
                                                    recorded, mine));
    }
  }
  const std::map<std::string, std::int64_t> experiments = idsByName("experiments");
  const std::map<std::string, std::int64_t> configs = idsByName("plannerConfigs");
  for (std::size_t s = 0; s < manifest.scenarios.size(); ++s) experiment_ids_[s] = experiments.at(manifest.scenarios[s].label);
  for (std::size_t c = 0; c < manifest.planners.size(); ++c) config_ids_[c] = configs.at(manifest.planners[c].label);
}

void ResultsDatabase::insertSetup(const Manifest& manifest, const std::vector<TrialSpec>& planned) {
  SqliteTransaction transaction(connection_);
  SqliteStatement meta = connection_.prepare("INSERT INTO bboe_sweep (key, value) VALUES (?, ?)");
  if (shard_) {
    meta.bind(1, std::string("shard")).bind(2, fmt::format("{}/{}", shard_->index, shard_->count)).run();
    SqliteStatement key = connection_.prepare("INSERT INTO bboe_shard_trials (key) VALUES (?)");
    for (const TrialSpec& trial : planned) key.bind(1, trial.key).run();
  }
  meta.bind(1, std::string("manifest_hash")).bind(2, fmt::format("{:016x}", manifest.hash())).run();
  meta.bind(1, std::string("manifest_name")).bind(2, manifest.name).run();
  meta.bind(1, std::string("manifest_source")).bind(2, manifest.source).run();
  meta.bind(1, std::string("manifest")).bind(2, manifest.canonical().dump(2)).run();
  meta.bind(1, std::string("trials")).bind(2, std::to_string(manifest.trialCount())).run();

  SqliteStatement experiment = connection_.prepare(
      "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed, setup) "
      "VALUES (?, 0, ?, 0, ?, 'BBoE 0.1.0', ?, ?, ?, ?, ?)");
  const std::string host = hostName();
  const std::string cpu = cpuModel();
  const std::string date = nowText();
  for (const ManifestScenario& s : manifest.scenarios) {
    const std::string setup = s.isRandom() ? fmt::format("random world: difficulty {}, seed {}", s.random_difficulty, s.random_seed)
                                           : "scenario file: " + s.path;
    experiment.bind(1, s.label)
        .bind(2, manifest.time_limit_s)
        .bind(3, static_cast<std::int64_t>(manifest.trialsOf(s)))
        .bind(4, host)
        .bind(5, cpu)
        .bind(6, date)
        .bind(7, static_cast<std::int64_t>(manifest.seed))
        .bind(8, fmt::format("manifest {} ({}); {}", manifest.name, manifest.source, setup))
        .run();
  }
  SqliteStatement config = connection_.prepare("INSERT INTO plannerConfigs (name, settings) VALUES (?, ?)");
  for (const PlannerConfig& p : manifest.planners) config.bind(1, p.label).bind(2, p.params.dump()).run();
  transaction.commit();
}

std::map<std::string, std::int64_t> ResultsDatabase::idsByName(const std::string& table) {
  std::map<std::string, std::int64_t> ids;
  SqliteStatement query = connection_.prepare("SELECT name, id FROM " + table);
  while (query.step()) ids[query.text(0)] = query.integer(1);
  return ids;
}

std::set<std::string> ResultsDatabase::finishedKeys() {
  std::set<std::string> keys;
  SqliteStatement query = connection_.prepare("SELECT run_key FROM runs");
  while (query.step()) keys.insert(query.text(0));
  return keys;
}

std::size_t ResultsDatabase::solvedCount() {
  SqliteStatement query = connection_.prepare("SELECT COUNT(*) FROM runs WHERE solved = 1");
  query.step();
  return static_cast<std::size_t>(query.integer(0));
}

void ResultsDatabase::record(const TrialOutcome& outcome, const std::string& solution_file) {
  const PlannerStatistics& st = outcome.statistics;
  const Solution& solution = outcome.solution;
  const bool has_solution = solution.solved;
  // NULL when there was nothing to validate, as OMPL leaves correct_solution unset then.
  const std::optional<double> validated = has_solution ? std::optional<double>(outcome.solved ? 1.0 : 0.0) : std::nullopt;
  SqliteTransaction transaction(connection_);
  SqliteStatement insert = connection_.prepare(
      "INSERT INTO runs (experimentid, plannerid, time, solved, status, approximate_solution, correct_solution, solution_length, "
      "solution_segments, graph_states, run_key, trial, seed, time_to_first_solution, cost, iterations, propagation_attempts, "
      "collision_checks, forward_tree_size, reverse_tree_size, time_nearest_neighbour, time_selection, time_propagation, "
      "time_collision, validated, verdict, solution_file, travel_time_before, travel_time_after, path_length_before, "
      "path_length_after, max_acceleration_before, max_acceleration_after, smoothing_solve_time, smoothed, setup_time, travel_time, "
      "time_optimal_travel_time, shortcut_length, time_to_first_connection) "
      "VALUES (?, ?, ?, ?, ?, 0, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  const auto as_int = [](auto v) { return static_cast<std::int64_t>(v); };
  insert.bind(1, experiment_ids_.at(outcome.spec.scenario_index))
      .bind(2, config_ids_.at(outcome.spec.config_index))
      .bind(3, outcome.wall_time_s)
      .bind(4, as_int(outcome.solved))
      .bind(5, as_int(static_cast<int>(outcome.status)))
      .bind(6, validated)
      .bind(7, has_solution ? std::optional<double>(solution.cost) : std::nullopt)
      .bind(8, as_int(solution.segments.size()))
      .bind(9, as_int(st.forward_tree_size + st.reverse_tree_size))
      .bind(10, outcome.spec.key)
      .bind(11, as_int(outcome.spec.trial))
      .bind(12, std::to_string(outcome.spec.seed))
      .bind(13, unlessNegative(st.time_to_first_solution_s))
      .bind(14, has_solution ? std::optional<double>(solution.cost) : std::nullopt)
      .bind(15, as_int(st.iterations))
      .bind(16, as_int(st.propagation_attempts))
      .bind(17, as_int(st.collision_checks))
      .bind(18, as_int(st.forward_tree_size))
      .bind(19, as_int(st.reverse_tree_size))
      .bind(20, st.phases.nearest_neighbour_s)
      .bind(21, st.phases.selection_s)
      .bind(22, st.phases.propagation_s)
      .bind(23, st.phases.collision_s)
      .bind(24, validated)
      .bind(25, outcome.verdict)
      .bind(26, solution_file);
  // Smoothing columns (smooth): the linear channel's peak acceleration (v or a), in m/s^2;
  // smoothing_solve_time is the whole time scaling with its validation, shortcuts excluded;
  // shortcut_length the path length after shortcuts (NULL without them).
  const auto smoothed = [&](auto field) -> std::optional<double> {
    if (!outcome.smoothing) return std::nullopt;
    return field(*outcome.smoothing);
  };
  const auto peak = [](const std::vector<double>& peaks) { return peaks.empty() ? 0.0 : peaks.front(); };
  insert.bind(27, smoothed([](const SmoothingReport& r) { return r.travel_time_before; }))
      .bind(28, smoothed([](const SmoothingReport& r) { return r.travel_time_after; }))
      .bind(29, smoothed([](const SmoothingReport& r) { return r.path_length_before; }))
      .bind(30, smoothed([](const SmoothingReport& r) { return r.path_length_after; }))
      .bind(31, smoothed([&](const SmoothingReport& r) { return peak(r.peak_acceleration_before); }))
      .bind(32, smoothed([&](const SmoothingReport& r) { return peak(r.peak_acceleration_after); }))
      .bind(33, smoothed([](const SmoothingReport& r) { return r.smoothing_time_s; }))
      .bind(34, smoothed([](const SmoothingReport& r) { return r.smoothed ? 1.0 : 0.0; }))
      .bind(35, solution.setup_time_s)
      .bind(36, has_solution ? std::optional<double>(travelTime(solution)) : std::nullopt)
      .bind(37, smoothed([](const SmoothingReport& r) { return r.time_optimal_travel_time; }))
      .bind(38, outcome.smoothing && outcome.smoothing->shortcut.applied
                    ? std::optional<double>(outcome.smoothing->shortcut.path_length_after)
                    : std::nullopt)
      // When a connecting search first joined its trees within delta_disc, seam still open:
      // the official Db-RRT-C counts a success there.
      .bind(39, unlessNegative(st.time_to_first_connection_s));
  insert.run();
  const std::int64_t run_id = connection_.lastInsertId();
  SqliteStatement progress = connection_.prepare("INSERT OR IGNORE INTO progress (runid, time, best_cost) VALUES (?, ?, ?)");
  for (const CostSample& sample : st.cost_over_time) progress.bind(1, run_id).bind(2, sample.time_s).bind(3, sample.cost).run();
  transaction.commit();
}

void ResultsDatabase::addTotalTime(double seconds) {
  SqliteStatement update = connection_.prepare("UPDATE experiments SET totaltime = totaltime + ?");
  update.bind(1, seconds).run();
}

}  // namespace bboe
