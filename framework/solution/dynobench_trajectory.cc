#include "framework/solution/dynobench_trajectory.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <optional>

#include "framework/core/text_file.h"
#include "framework/scenario/yaml_field.h"

namespace bboe {

namespace {

template <typename Row>
std::vector<Row> readRows(const YamlField& rows, int width) {
  std::vector<Row> out;
  for (const YamlField& row : rows.elements()) {
    const std::vector<double> values = row.numbers(static_cast<std::size_t>(width));
    out.push_back(Eigen::Map<const Eigen::VectorXd>(values.data(), width));
  }
  return out;
}

}  // namespace

DynobenchTrajectory loadDynobenchTrajectory(const std::string& path, const System& system) {
  const YamlField root = YamlField::parseDocument(readTextFile(path, "trajectory file"), path);
  YamlField body = root;
  if (const std::optional<YamlField> result = root.optional("result")) {
    if (!result->isList()) {
      body = *result;
    } else {
      const std::vector<YamlField> results = result->elements();
      if (results.empty()) result->fail("an empty list of results");
      body = results.front();
    }
  }
  DynobenchTrajectory t;
  t.states = readRows<State>(body["states"], system.stateDim());
  t.actions = readRows<Control>(body["actions"], system.controlDim());
  if (t.actions.empty()) body["actions"].fail("empty");
  if (t.states.size() != t.actions.size() + 1) {
    body["states"].fail(fmt::format("{} states for {} actions; dynobench needs one more state than actions",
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
  const std::vector<State> states = stepStates(solution.start, actions, system);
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
