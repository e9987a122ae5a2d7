#include "framework/solution/solution.h"

#include <fmt/core.h>

#include <cmath>

#include "framework/core/input_error.h"
#include "framework/core/text_file.h"

namespace bboe {

namespace {

constexpr const char* kFormat = "bboe-solution/1";

template <typename Vector>
nlohmann::json vectorToJson(const Vector& v) {
  nlohmann::json array = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) array.push_back(v[i]);
  return array;
}

// Reads fields of one JSON document, naming `source` and the field path in every error.
class FieldReader {
 public:
  explicit FieldReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw InputError(source_, path, message);
  }

  const nlohmann::json& member(const nlohmann::json& object, const std::string& path, const char* key) const {
    if (!object.is_object()) fail(path, "must be an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(join(path, key), "missing");
    return *it;
  }

  double finiteNumber(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, fmt::format("must be a number, got {}", value.type_name()));
    const double d = value.get<double>();
    if (!std::isfinite(d)) fail(path, "must be finite");
    return d;
  }

  double nonNegativeNumber(const nlohmann::json& value, const std::string& path) const {
    const double d = finiteNumber(value, path);
    if (d < 0.0) fail(path, fmt::format("must not be negative, got {}", d));
    return d;
  }

  std::string string(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_string()) fail(path, fmt::format("must be a string, got {}", value.type_name()));
    return value.get<std::string>();
  }

  bool boolean(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_boolean()) fail(path, fmt::format("must be true or false, got {}", value.type_name()));
    return value.get<bool>();
  }

  std::uint64_t unsignedInteger(const nlohmann::json& value, const std::string& path) const {
    // A non-negative integer literal parses as number_unsigned; anything else is refused.
    if (!value.is_number_unsigned()) fail(path, "must be a non-negative integer");
    return value.get<std::uint64_t>();
  }

  const nlohmann::json& object(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_object()) fail(path, fmt::format("must be an object, got {}", value.type_name()));
    return value;
  }

  const nlohmann::json& array(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_array()) fail(path, fmt::format("must be an array, got {}", value.type_name()));
    return value;
  }

  // A non-empty array of finite numbers of at most `max_size` entries, as an Eigen vector.
  template <typename Vector>
  Vector vector(const nlohmann::json& value, const std::string& path, int max_size) const {
    array(value, path);
    if (value.empty() || static_cast<int>(value.size()) > max_size) {
      fail(path, fmt::format("must have 1 to {} entries, got {}", max_size, value.size()));
    }
    Vector v(static_cast<Eigen::Index>(value.size()));
    for (std::size_t i = 0; i < value.size(); ++i) {
      v[static_cast<Eigen::Index>(i)] = finiteNumber(value[i], fmt::format("{}[{}]", path, i));
    }
    return v;
  }

  static std::string join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }

 private:
  const std::string& source_;
};

Segment segmentFromJson(const FieldReader& r, const nlohmann::json& j, const std::string& path) {
  Segment s;
  s.control = r.vector<Control>(r.member(j, path, "control"), path + ".control", kMaxControlDim);
  s.duration = r.nonNegativeNumber(r.member(j, path, "duration"), path + ".duration");
  s.end = r.vector<State>(r.member(j, path, "end"), path + ".end", kMaxStateDim);
  return s;
}

}  // namespace

double travelTime(const Solution& solution) {
  double total = 0.0;
  for (const Segment& s : solution.segments) total += s.duration;
  return total;
}

nlohmann::json solutionToJson(const Solution& solution) {
  nlohmann::json segments = nlohmann::json::array();
  for (const Segment& s : solution.segments) {
    segments.push_back({{"control", vectorToJson(s.control)}, {"duration", s.duration}, {"end", vectorToJson(s.end)}});
  }
  return {
      {"format", kFormat},
      {"scenario", solution.scenario},
      {"system", solution.system},
      {"planner", {{"name", solution.planner_name}, {"params", solution.planner_params}}},
      {"seed", solution.seed},
      {"solved", solution.solved},
      {"time_s", solution.time_s},
      {"setup_time_s", solution.setup_time_s},
      {"cost", solution.cost},
      {"travel_time_s", travelTime(solution)},
      {"dt", solution.dt},
      {"start", vectorToJson(solution.start)},
      {"segments", std::move(segments)},
      {"statistics", solution.statistics},
  };
}

Solution solutionFromJson(const nlohmann::json& j, const std::string& source) {
  const FieldReader r(source);
  r.object(j, "");
  const std::string format = r.string(r.member(j, "", "format"), "format");
  if (format != kFormat) r.fail("format", fmt::format("unknown format '{}', expected '{}'", format, kFormat));

  // Required: format, system, dt, start, segments. The rest is optional (docs/solution-format.md).
  Solution s;
  s.system = r.string(r.member(j, "", "system"), "system");
  if (j.contains("scenario")) s.scenario = r.string(j["scenario"], "scenario");
  if (j.contains("planner")) {
    const nlohmann::json& planner = r.object(j["planner"], "planner");
    if (planner.contains("name")) s.planner_name = r.string(planner["name"], "planner.name");
    if (planner.contains("params")) s.planner_params = r.object(planner["params"], "planner.params");
  }
  if (j.contains("seed")) s.seed = r.unsignedInteger(j["seed"], "seed");
  // A file of another tool that does not say is a solution to validate.
  s.solved = j.contains("solved") ? r.boolean(j["solved"], "solved") : true;
  if (j.contains("time_s")) s.time_s = r.nonNegativeNumber(j["time_s"], "time_s");
  if (j.contains("setup_time_s")) s.setup_time_s = r.nonNegativeNumber(j["setup_time_s"], "setup_time_s");
  s.cost_recorded = j.contains("cost");
  if (s.cost_recorded) s.cost = r.nonNegativeNumber(j["cost"], "cost");
  if (j.contains("travel_time_s")) s.recorded_travel_time_s = r.nonNegativeNumber(j["travel_time_s"], "travel_time_s");
  s.dt = r.finiteNumber(r.member(j, "", "dt"), "dt");
  if (s.dt <= 0.0) r.fail("dt", fmt::format("must be positive, got {}", s.dt));
  s.start = r.vector<State>(r.member(j, "", "start"), "start", kMaxStateDim);

  const nlohmann::json& segments = r.array(r.member(j, "", "segments"), "segments");
  s.segments.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    s.segments.push_back(segmentFromJson(r, segments[i], fmt::format("segments[{}]", i)));
  }
  if (j.contains("statistics")) s.statistics = r.object(j["statistics"], "statistics");
  return s;
}

Solution loadSolution(const std::string& path) {
  const std::string text = readTextFile(path, "file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "", fmt::format("not valid JSON (byte {})", e.byte));
  }
  return solutionFromJson(j, path);
}

void saveSolution(const Solution& solution, const std::string& path) {
  writeFileAtomically(path, solutionToJson(solution).dump(2) + "\n");
}

}  // namespace bboe
