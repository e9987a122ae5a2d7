#pragma once
// The solution file format "bboe-solution/1" (JSON) and its atomic writer.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/types.h"

namespace bboe {

struct Segment {
  Control control;
  double duration = 0.0;  // seconds, a whole number of dt steps
  State end;              // the state after applying control for duration from the previous end
};

struct Solution {
  std::string scenario;
  std::string system;
  std::string planner_name;
  nlohmann::json planner_params = nlohmann::json::object();
  std::uint64_t seed = 0;
  bool solved = false;
  double time_s = 0.0;        // planning, from the start of the clock
  double setup_time_s = 0.0;  // optional: bundle loading and indexing before the clock
  double cost = 0.0;  // (x, y) distance travelled, summed over integration steps
  bool cost_recorded = true;  // false for a file without "cost": the validator then has none to check
  // The file's travel_time_s as read (a writer records travelTime(solution), in seconds, the
  // unit dynobench and iDb-A* report); validateSolution checks it against the segments.
  std::optional<double> recorded_travel_time_s;
  double dt = 0.1;
  State start;
  std::vector<Segment> segments;
  nlohmann::json statistics = nlohmann::json::object();  // planner statistics, free-form
};

// The time the path takes to drive: its segments' durations summed, in seconds.
double travelTime(const Solution& solution);

nlohmann::json solutionToJson(const Solution& solution);
// Required: format, system, dt, start and segments (each with control, duration and end); the
// rest is optional (docs/solution-format.md), "solved" true when absent. Numbers must be finite
// (time_s, cost and durations also non-negative, dt positive); unknown keys are ignored. Throws InputError naming `source` and the field path, e.g.
// "segments[3].end", on any malformed content.
Solution solutionFromJson(const nlohmann::json& j, const std::string& source);
Solution loadSolution(const std::string& path);
// Writes to a temporary file beside `path`, then renames: readers never see half a file.
void saveSolution(const Solution& solution, const std::string& path);

// Writes `content` to `path` atomically (temporary file, fsync, rename).
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace bboe
