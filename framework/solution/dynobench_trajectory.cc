#include "framework/solution/dynobench_trajectory.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>

#include "framework/core/angles.h"
#include "framework/core/input_error.h"

namespace bboe {

namespace {

template <typename Row>
std::vector<Row> readRows(const YAML::Node& node, const std::string& path, const std::string& key, int width) {
  const YAML::Node rows = node[key];
  if (!rows || !rows.IsSequence()) throw InputError(path, key, "missing, or not a list");
  std::vector<Row> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string field = fmt::format("{}[{}]", key, i);
    if (!rows[i].IsSequence() || static_cast<int>(rows[i].size()) != width) {
      throw InputError(path, field, fmt::format("expected a list of {} numbers", width));
    }
    Row row(width);
    for (int k = 0; k < width; ++k) {
      try {
        row[k] = rows[i][static_cast<std::size_t>(k)].as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(path, fmt::format("{}[{}]", field, k), "not a number");
      }
      if (!std::isfinite(row[k])) throw InputError(path, fmt::format("{}[{}]", field, k), "not finite");
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

DynobenchTrajectory loadDynobenchTrajectory(const std::string& path, const System& system) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open the trajectory file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", fmt::format("not YAML: {}", e.what()));
  }
  if (!root.IsMap()) throw InputError(path, "", "expected a map with states and actions");
  YAML::Node body = root;
  if (root["result"]) body = root["result"].IsSequence() ? root["result"][0] : root["result"];
  if (!body.IsMap()) throw InputError(path, "result", "expected a map with states and actions");
  DynobenchTrajectory t;
  t.states = readRows<State>(body, path, "states", system.stateDim());
  t.actions = readRows<Control>(body, path, "actions", system.controlDim());
  if (t.actions.empty()) throw InputError(path, "actions", "empty");
  if (t.states.size() != t.actions.size() + 1) {
    throw InputError(path, "states", fmt::format("{} states for {} actions; dynobench needs one more state than actions",
                                                 t.states.size(), t.actions.size()));
  }
  return t;
}

Solution solutionFromDynobench(const DynobenchTrajectory& trajectory, const System& system, const std::string& scenario) {
  Solution s = solutionFromControls(trajectory.states.front(), trajectory.actions, system, scenario);
  s.planner_name = "dynobench import";
  return s;
}

std::string dynobenchTrajectoryYaml(const Solution& solution, const System& system) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  const std::vector<Control> actions = stepControls(solution, system);
  std::vector<State> states{solution.start};
  for (const Control& u : actions) states.push_back(system.step(states.back(), u));
  out << YAML::Key << "cost" << YAML::Value << system.dt() * static_cast<double>(actions.size());
  out << YAML::Key << "num_states" << YAML::Value << states.size();
  out << YAML::Key << "states" << YAML::Value << YAML::BeginSeq;
  for (const State& x : states) out << YAML::Flow << std::vector<double>(x.data(), x.data() + x.size());
  out << YAML::EndSeq;
  out << YAML::Key << "num_actions" << YAML::Value << actions.size();
  out << YAML::Key << "actions" << YAML::Value << YAML::BeginSeq;
  for (const Control& u : actions) out << YAML::Flow << std::vector<double>(u.data(), u.data() + u.size());
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace bboe
