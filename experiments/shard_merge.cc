#include "experiments/shard_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <optional>

#include "experiments/results_db.h"
#include "experiments/run_status.h"
#include "experiments/sqlite_handle.h"
#include "framework/core/input_error.h"

namespace bboe {

namespace {

namespace fs = std::filesystem;

struct ShardFile {
  fs::path path;
  std::string hash, name;
  int index = 0, count = 0;
};

ShardFile readShard(const fs::path& path) {
  SqliteConnection db(path.string(), SQLITE_OPEN_READONLY);
  ShardFile shard{path, sweepRecord(db, "manifest_hash"), sweepRecord(db, "manifest_name")};
  const std::string spec = sweepRecord(db, "shard");
  const std::size_t slash = spec.find('/');
  if (shard.hash.empty() || slash == std::string::npos) {
    throw InputError(path.string(), "shard", "not a shard database of `bboe sweep --shard`");
  }
  std::from_chars(spec.data(), spec.data() + slash, shard.index);
  std::from_chars(spec.data() + slash + 1, spec.data() + spec.size(), shard.count);
  return shard;
}

std::size_t count(SqliteConnection& db, const std::string& sql) {
  SqliteStatement query = db.prepare(sql);
  query.step();
  return static_cast<std::size_t>(query.integer(0));
}

// The columns of `runs` but its id, in the merged database's order.
std::vector<std::string> runColumns(SqliteConnection& db) {
  std::vector<std::string> columns;
  for (SqliteStatement info = db.prepare("PRAGMA table_info(runs)"); info.step();) {
    if (info.text(1) != "id") columns.push_back(info.text(1));
  }
  return columns;
}

}  // namespace

bool MergeReport::complete() const {
  return missing.empty() && std::all_of(shards.begin(), shards.end(), [](const ShardState& s) { return s.finished == s.planned; });
}

MergeReport mergeShards(const std::string& dir) {
  const fs::path shard_dir = fs::path(dir) / "shards";
  std::vector<ShardFile> shards;
  if (fs::is_directory(shard_dir)) {
    for (const auto& entry : fs::directory_iterator(shard_dir)) {
      if (entry.path().extension() == ".db") shards.push_back(readShard(entry.path()));
    }
  }
  if (shards.empty()) throw InputError(dir, "shards", "no shard databases in shards/ (bboe sweep --shard I/N --out DIR)");
  std::sort(shards.begin(), shards.end(), [](const ShardFile& a, const ShardFile& b) { return a.index < b.index; });
  // The manifest the shards must share: DIR/results.db's when a merge has bound it, else the
  // one most shards hold (ties to the lowest index), so the odd shard out is the one named.
  const fs::path merged_path = fs::path(dir) / "results.db";
  std::string bound;
  if (fs::exists(merged_path)) {
    SqliteConnection existing(merged_path.string(), SQLITE_OPEN_READONLY);
    SqliteStatement has_meta = existing.prepare("SELECT COUNT(*) FROM sqlite_master WHERE name = 'bboe_sweep'");
    has_meta.step();
    if (has_meta.integer(0) > 0) bound = sweepRecord(existing, "manifest_hash");
  }
  const ShardFile* reference = &shards.front();
  if (!bound.empty()) {
    for (const ShardFile& s : shards) {
      if (s.hash == bound) {
        reference = &s;
        break;
      }
    }
  } else {
    std::size_t best = 0;
    for (const ShardFile& s : shards) {
      const auto same = static_cast<std::size_t>(
          std::count_if(shards.begin(), shards.end(), [&](const ShardFile& o) { return o.hash == s.hash && o.count == s.count; }));
      if (same > best) {
        best = same;
        reference = &s;
      }
    }
  }
  for (const ShardFile& s : shards) {
    if (!bound.empty() && s.hash != bound) {
      throw InputError(s.path.string(), "manifest",
                       fmt::format("is shard {}/{} of manifest '{}' (hash {}), not of the manifest results.db holds (hash {})",
                                   s.index, s.count, s.name, s.hash, bound));
    }
    if (s.hash != reference->hash || s.count != reference->count) {
      throw InputError(s.path.string(), "manifest",
                       fmt::format("is shard {}/{} of manifest '{}' (hash {}), not of '{}' (hash {}) as {} is", s.index, s.count,
                                   s.name, s.hash, reference->name, reference->hash, reference->path.filename().string()));
    }
  }
  const ShardFile& first = *reference;

  MergeReport report;
  report.shard_count = first.count;
  for (int i = 0; i < first.count; ++i) {
    if (std::none_of(shards.begin(), shards.end(), [i](const ShardFile& s) { return s.index == i; })) report.missing.push_back(i);
  }
  // The merged database: our schema, bound to the shards' manifest.
  { ResultsDatabase create(dir); }  // creates or upgrades the schema
  SqliteConnection merged(merged_path.string(), SQLITE_OPEN_READWRITE);
  merged.execute("PRAGMA foreign_keys=ON");
  const std::vector<std::string> columns = runColumns(merged);
  std::string names, selected;
  for (const std::string& c : columns) {
    names += (names.empty() ? "" : ", ") + c;
    if (c == "experimentid") {
      selected += std::string(selected.empty() ? "" : ", ") +
                  "(SELECT m.id FROM main.experiments m JOIN s.experiments e ON m.name = e.name WHERE e.id = r.experimentid)";
    } else if (c == "plannerid") {
      selected += std::string(selected.empty() ? "" : ", ") +
                  "(SELECT m.id FROM main.plannerConfigs m JOIN s.plannerConfigs p ON m.name = p.name WHERE p.id = r.plannerid)";
    } else {
      selected += (selected.empty() ? "r." : ", r.") + c;
    }
  }
  const std::size_t before = count(merged, "SELECT COUNT(*) FROM runs");
  std::map<std::string, double> total_time;  // per experiment name, over every shard
  // One transaction per shard (SQLite attaches outside transactions): each shard's runs land
  // whole or not at all, and a rerun adds what is missing.
  for (const ShardFile& s : shards) {
    SqliteStatement attach = merged.prepare("ATTACH DATABASE ? AS s");
    attach.bind(1, s.path.string()).run();
    SqliteTransaction transaction(merged);
    if (bound.empty() && &s == &shards.front()) {
      // The setup of the sweep, as the first shard recorded it (every shard records the same).
      merged.execute("INSERT INTO main.experiments (name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, "
                     "date, seed, setup) SELECT name, 0, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed, "
                     "setup FROM s.experiments ORDER BY id");
      merged.execute("INSERT INTO main.plannerConfigs (name, settings) SELECT name, settings FROM s.plannerConfigs ORDER BY id");
      merged.execute("INSERT OR IGNORE INTO main.bboe_sweep (key, value) SELECT key, value FROM s.bboe_sweep WHERE key <> 'shard'");
    }
    merged.execute(fmt::format("INSERT OR IGNORE INTO main.runs ({}) SELECT {} FROM s.runs r ORDER BY r.run_key", names, selected));
    merged.execute("INSERT OR IGNORE INTO main.progress (runid, time, best_cost) SELECT m.id, p.time, p.best_cost FROM s.progress p "
                   "JOIN s.runs r ON p.runid = r.id JOIN main.runs m ON m.run_key = r.run_key");
    for (SqliteStatement times = merged.prepare("SELECT name, totaltime FROM s.experiments"); times.step();) {
      total_time[times.text(0)] += times.real(1);
    }
    ShardState state{s.index, count(merged, "SELECT COUNT(*) FROM s.bboe_shard_trials"), count(merged, "SELECT COUNT(*) FROM s.runs"),
                     count(merged, fmt::format("SELECT COUNT(*) FROM s.runs WHERE status = {}", static_cast<int>(RunStatus::kCrash)))};
    report.shards.push_back(state);
    transaction.commit();
    merged.execute("DETACH DATABASE s");
  }
  SqliteTransaction transaction(merged);
  SqliteStatement update = merged.prepare("UPDATE experiments SET totaltime = ? WHERE name = ?");
  for (const auto& [name, seconds] : total_time) update.bind(1, seconds).bind(2, name).run();
  transaction.commit();
  report.runs = count(merged, "SELECT COUNT(*) FROM runs");
  report.added = report.runs - before;
  return report;
}

}  // namespace bboe
