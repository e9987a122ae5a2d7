#include "experiments/ompl_log_export.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "experiments/run_status.h"
#include "experiments/sqlite_handle.h"
#include "framework/core/input_error.h"
#include "framework/solution/solution.h"

namespace bboe {
namespace {

struct RunProperty {
  const char* column;
  const char* type;  // OMPL's property types; "ENUM" as OMPL itself writes status
};

// The numeric run columns; text ones (verdict, key, file) have no place in an OMPL log.
constexpr RunProperty kProperties[] = {
    {"time", "REAL"},
    {"solved", "BOOLEAN"},
    {"status", "ENUM"},
    {"approximate_solution", "BOOLEAN"},
    {"correct_solution", "BOOLEAN"},
    {"solution_length", "REAL"},
    {"solution_segments", "INTEGER"},
    {"graph_states", "INTEGER"},
    {"trial", "INTEGER"},
    {"time_to_first_solution", "REAL"},
    {"cost", "REAL"},
    {"iterations", "INTEGER"},
    {"propagation_attempts", "INTEGER"},
    {"collision_checks", "INTEGER"},
    {"forward_tree_size", "INTEGER"},
    {"reverse_tree_size", "INTEGER"},
    {"time_nearest_neighbour", "REAL"},
    {"time_selection", "REAL"},
    {"time_propagation", "REAL"},
    {"time_collision", "REAL"},
    {"validated", "BOOLEAN"},
};

std::string propertyName(const std::string& column) {
  std::string name = column;
  for (char& c : name)
    if (c == '_') c = ' ';  // the parser joins the words back with '_'
  return name;
}

std::string cell(const SqliteStatement& row, int column) {
  if (row.isNull(column)) return "";
  return row.text(column);
}

// "_<experiment>" before the extension when there are several experiments.
std::string logPath(const std::string& log_file, const std::string& experiment, bool several) {
  if (!several) return log_file;
  const std::filesystem::path p(log_file);
  return (p.parent_path() / (p.stem().string() + "_" + experiment + p.extension().string())).string();
}

std::string experimentLog(SqliteConnection& db, std::int64_t experiment_id) {
  SqliteStatement e = db.prepare(
      "SELECT name, hostname, date, setup, cpuinfo, seed, timelimit, memorylimit, runcount, totaltime FROM experiments WHERE id = ?");
  e.bind(1, experiment_id);
  e.step();
  std::string log = fmt::format("BBoE version 0.1.0\nExperiment {}\nRunning on {}\nStarting at {}\n<<<|\n{}\n|>>>\n<<<|\n{}\n|>>>\n",
                                e.text(0), e.text(1), e.text(2), e.text(3), e.text(4));
  log += fmt::format("{} is the random seed\n{} seconds per run\n{} MB per run\n{} runs per planner\n{} seconds spent to collect the data\n",
                     e.text(5), e.text(6), e.text(7), e.text(8), e.text(9));
  log += "1 enum types\nstatus";
  for (const std::string_view name : kRunStatusNames) log += fmt::format("|{}", name);
  log += "\n";

  SqliteStatement planners = db.prepare(
      "SELECT DISTINCT p.id, p.name, p.settings FROM plannerConfigs p JOIN runs r ON r.plannerid = p.id WHERE r.experimentid = ? ORDER BY p.id");
  planners.bind(1, experiment_id);
  std::vector<std::tuple<std::int64_t, std::string, std::string>> configs;
  while (planners.step()) configs.emplace_back(planners.integer(0), planners.text(1), planners.text(2));
  log += fmt::format("{} planners\n", configs.size());

  std::string columns;
  for (const RunProperty& p : kProperties) columns += (columns.empty() ? "" : ", ") + std::string(p.column);
  for (const auto& [id, name, settings] : configs) {
    log += fmt::format("{}\n1 common properties\nsettings = {}\n{} properties for each run\n", name, settings, std::size(kProperties));
    for (const RunProperty& p : kProperties) log += fmt::format("{} {}\n", propertyName(p.column), p.type);
    SqliteStatement runs = db.prepare("SELECT " + columns + " FROM runs WHERE experimentid = ? AND plannerid = ? ORDER BY trial");
    runs.bind(1, experiment_id).bind(2, id);
    std::string rows;
    std::size_t count = 0;
    while (runs.step()) {
      for (int c = 0; c < runs.columnCount(); ++c) rows += cell(runs, c) + "; ";
      rows += "\n";
      ++count;
    }
    log += fmt::format("{} runs\n{}.\n", count, rows);
  }
  return log;
}

}  // namespace

std::vector<std::string> exportOmplLogs(const std::string& results_dir, const std::string& log_file) {
  const std::string db_path = (std::filesystem::path(results_dir) / "results.db").string();
  if (!std::filesystem::is_regular_file(db_path)) throw InputError(results_dir, "results.db", "no results database here (run `bboe sweep` first)");
  SqliteConnection db(db_path, SQLITE_OPEN_READONLY);
  SqliteStatement experiments = db.prepare("SELECT id, name FROM experiments ORDER BY id");
  std::vector<std::pair<std::int64_t, std::string>> list;
  while (experiments.step()) list.emplace_back(experiments.integer(0), experiments.text(1));
  std::vector<std::string> written;
  for (const auto& [id, name] : list) {
    const std::string path = logPath(log_file, name, list.size() > 1);
    writeFileAtomically(path, experimentLog(db, id));
    written.push_back(path);
  }
  return written;
}

}  // namespace bboe
