#include "experiments/manifest.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "framework/bundle/checksum.h"
#include "framework/core/input_error.h"
#include "framework/core/text_file.h"
#include "strategies/registries.h"
#include "framework/scenario/random_scenario.h"
#include "framework/scenario/yaml_field.h"

namespace bboe {
namespace {

// A YAML node with its key path, so that every check can name where it failed.
struct Node {
  YAML::Node yaml;
  std::string source;
  std::string path;

  YamlField field() const { return YamlField(yaml, source, path); }
  [[noreturn]] void fail(const std::string& message) const { field().fail(message); }
  Node child(const std::string& key) const {
    const YAML::Node& map = yaml;  // const: looking a key up must not insert it
    return {map[key], source, path.empty() ? key : path + "." + key};
  }
  Node element(std::size_t i) const { return {yaml[i], source, fmt::format("{}[{}]", path, i)}; }
  bool present() const { return yaml && !yaml.IsNull(); }
};

void expectOnlyKeys(const Node& map, const std::set<std::string>& allowed) {
  if (!map.yaml.IsMap()) map.fail("expected a map of key: value");
  for (const auto& entry : map.yaml) {
    const std::string key = entry.first.as<std::string>();
    if (allowed.count(key) == 0) {
      std::string known;
      for (const std::string& k : allowed) known += (known.empty() ? "" : ", ") + k;
      map.child(key).fail("unknown key (known: " + known + ")");
    }
  }
}

Node required(const Node& map, const std::string& key) {
  Node child = map.child(key);
  // A missing key has no position of its own: report it at its map's.
  if (!child.present()) YamlField(map.yaml, map.source, child.path).fail("required key is missing");
  return child;
}

std::uint64_t integer(const Node& node, std::uint64_t min) {
  const double value = node.field().number();
  if (value != std::floor(value) || value < static_cast<double>(min) || value > 9.007199254740992e15) {
    node.fail(fmt::format("expected a whole number >= {}", min));
  }
  return static_cast<std::uint64_t>(value);
}

std::vector<Node> elements(const Node& list) {
  if (!list.yaml.IsSequence()) list.fail("expected a list");
  if (list.yaml.size() == 0) list.fail("the list is empty");
  std::vector<Node> out;
  for (std::size_t i = 0; i < list.yaml.size(); ++i) out.push_back(list.element(i));
  return out;
}

// {difficulty, count, seed}: `count` worlds, world i generated from seed + i, so that growing
// `count` keeps the worlds already run.
void addRandomFamily(const Node& spec, std::vector<ManifestScenario>& out) {
  expectOnlyKeys(spec, {"difficulty", "count", "seed"});
  const Node difficulty_node = required(spec, "difficulty");
  const std::string difficulty = difficulty_node.field().text();
  try {
    difficultyByName(difficulty);
  } catch (const InputError& e) {
    difficulty_node.fail(fmt::format("unknown difficulty '{}'", difficulty));
  }
  const std::uint64_t count = integer(required(spec, "count"), 1);
  const std::uint64_t seed = integer(required(spec, "seed"), 0);
  for (std::uint64_t i = 0; i < count; ++i) {
    out.push_back({fmt::format("random_{}_s{}_{:02}", difficulty, seed, i), "", difficulty, seed + i});
  }
}

// A file, given as its path or as {path, trials, label}: a scenario of its own trial count, as
// the official benchmark's fixed worlds (50 trials) beside its tiers (10 worlds x 5), or of its
// own label, as dynobench's problems (unicycle1_v0/bugtrap_0.yaml beside unicycle2_v0/bugtrap_0.yaml).
void addScenarioFile(const Node& path_node, int trials, std::string label, const std::filesystem::path& base_dir,
                     std::vector<ManifestScenario>& out) {
  const std::filesystem::path relative = path_node.field().text();
  const std::filesystem::path path = (base_dir / relative).lexically_normal();
  // The error_code form: a name the file system refuses (too long, say) is a missing file too.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) path_node.fail("no such scenario file: " + path.string());
  out.push_back({label.empty() ? path.stem().string() : std::move(label), path.string(), "", 0, trials});
}

void addScenario(const Node& item, const std::filesystem::path& base_dir, std::vector<ManifestScenario>& out) {
  if (!item.yaml.IsMap()) return addScenarioFile(item, 0, "", base_dir, out);
  if (item.yaml["random"]) {
    expectOnlyKeys(item, {"random"});
    return addRandomFamily(required(item, "random"), out);
  }
  expectOnlyKeys(item, {"path", "trials", "label"});
  const int trials = item.yaml["trials"] ? static_cast<int>(integer(required(item, "trials"), 1)) : 0;
  std::string label;
  if (item.yaml["label"]) {
    const Node label_node = required(item, "label");
    label = label_node.field().text();
    if (label.empty() || label.find_first_of("/\\ ") != std::string::npos) label_node.fail("a label is a non-empty name without slashes or spaces");
  }
  if (!item.yaml["trials"] && label.empty()) item.fail("give trials or label beside path (or the path alone)");
  addScenarioFile(required(item, "path"), trials, std::move(label), base_dir, out);
}

std::vector<ManifestScenario> parseScenarios(const Node& node, const std::filesystem::path& base_dir) {
  std::vector<ManifestScenario> scenarios;
  if (node.yaml.IsMap()) {
    addScenario(node, base_dir, scenarios);
  } else {
    for (const Node& item : elements(node)) addScenario(item, base_dir, scenarios);
  }
  std::set<std::string> labels;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    if (!labels.insert(scenarios[i].label).second) {
      node.fail(fmt::format("scenario '{}' appears twice", scenarios[i].label));
    }
  }
  return scenarios;
}

// ParamSet names the parameter but not where it sits in the manifest; keep its message only.
std::string messageOf(const InputError& e) {
  const std::size_t prefix = e.file().size() + 2 + (e.field().empty() ? 0 : e.field().size() + 2);
  const std::string what = e.what();
  return what.size() > prefix ? what.substr(prefix) : what;
}

struct ParamAxis {
  std::string key;
  std::vector<Node> values;
};

std::vector<ParamAxis> paramAxes(const Node& params) {
  std::vector<ParamAxis> axes;
  if (!params.present()) return axes;
  if (!params.yaml.IsMap()) params.fail("expected a map of parameter: value or [values]");
  for (const auto& entry : params.yaml) {
    const std::string key = entry.first.as<std::string>();
    const Node value = params.child(key);
    if (value.yaml.IsSequence()) {
      if (value.yaml.size() == 0) value.fail("an empty list of values makes an empty grid");
      axes.push_back({key, elements(value)});
    } else {
      axes.push_back({key, {value}});
    }
  }
  return axes;
}

PlannerConfig makeConfig(const std::string& planner, const std::vector<ParamAxis>& axes, const std::vector<std::size_t>& pick) {
  const std::unique_ptr<Planner> instance = plannerRegistry().make(planner);
  PlannerConfig config{planner, nlohmann::json::object(), planner};
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const Node& value = axes[a].values[pick[a]];
    if (!value.yaml.IsScalar()) value.fail("expected a number or a boolean");
    try {
      instance->params().set(axes[a].key, value.yaml.Scalar(), value.source);
    } catch (const InputError& e) {
      value.fail(messageOf(e));
    }
    config.params[axes[a].key] = instance->params().values()[axes[a].key];
  }
  if (!config.params.empty()) {
    std::string list;
    for (const auto& [key, value] : config.params.items()) list += fmt::format("{}{}={}", list.empty() ? "" : ",", key, value.dump());
    config.label = planner + "[" + list + "]";
  }
  return config;
}

void addPlannerGrid(const Node& entry, std::vector<PlannerConfig>& out) {
  expectOnlyKeys(entry, {"name", "params"});
  const Node name_node = required(entry, "name");
  const std::string name = name_node.field().text();
  if (!plannerRegistry().find(name)) {
    name_node.fail(fmt::format("unknown planner '{}' (known: {})", name, fmt::join(plannerRegistry().names(), ", ")));
  }
  const std::vector<ParamAxis> axes = paramAxes(entry.child("params"));
  // Odometer over the axes: the last parameter varies fastest.
  std::vector<std::size_t> pick(axes.size(), 0);
  for (;;) {
    out.push_back(makeConfig(name, axes, pick));
    std::size_t a = axes.size();
    while (a > 0 && ++pick[a - 1] == axes[a - 1].values.size()) pick[--a] = 0;
    if (a == 0) break;
  }
}

std::vector<PlannerConfig> parsePlanners(const Node& node) {
  std::vector<PlannerConfig> configs;
  for (const Node& entry : elements(node)) {
    const std::size_t before = configs.size();
    addPlannerGrid(entry, configs);
    for (std::size_t i = before; i < configs.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (configs[j].label == configs[i].label) entry.fail(fmt::format("configuration '{}' appears twice", configs[i].label));
      }
    }
  }
  return configs;
}

bool boolean(const Node& node) {
  const std::string text = node.field().text();
  if (text != "true" && text != "false") node.fail("expected true or false");
  return text == "true";
}

std::optional<SmoothingOptions> parseSmoothing(const Node& node) {
  SmoothingOptions options;
  if (!node.yaml.IsMap()) {
    if (!boolean(node)) return std::nullopt;
    return options;
  }
  expectOnlyKeys(node, {"shortcut", "shortcut_time", "refine", "max_time_increase"});
  if (const Node n = node.child("shortcut"); n.present()) options.shortcut = boolean(n);
  if (const Node n = node.child("shortcut_time"); n.present()) {
    options.shortcuts.time_budget_s = n.field().number();
    if (options.shortcuts.time_budget_s <= 0.0) n.fail("expected a positive number of seconds");
  }
  if (const Node n = node.child("refine"); n.present()) options.refine = boolean(n);
  if (const Node n = node.child("max_time_increase"); n.present()) {
    options.refinement.max_time_increase = n.field().number();
    if (options.refinement.max_time_increase < 0.0) n.fail("expected a non-negative fraction");
  }
  return options;
}

}  // namespace

std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const std::string& source) {
  std::unique_ptr<Planner> planner = plannerRegistry().make(config.planner);
  for (const auto& [key, value] : config.params.items()) planner->params().set(key, value, source);
  return planner;
}

nlohmann::json Manifest::canonical() const {
  nlohmann::json scenario_list = nlohmann::json::array();
  for (const ManifestScenario& s : scenarios) {
    nlohmann::json entry = s.isRandom() ? nlohmann::json{{"label", s.label}, {"difficulty", s.random_difficulty}, {"seed", s.random_seed}}
                                        : nlohmann::json{{"label", s.label}, {"path", s.path}};
    if (s.trials > 0) entry["trials"] = s.trials;  // absent otherwise, so older manifests keep their hash
    scenario_list.push_back(std::move(entry));
  }
  nlohmann::json planner_list = nlohmann::json::array();
  for (const PlannerConfig& p : planners) planner_list.push_back({{"planner", p.planner}, {"params", p.params}, {"label", p.label}});
  nlohmann::json j = {{"name", name},           {"scenarios", scenario_list}, {"planners", planner_list},
                      {"trials", trials},       {"time_limit_s", time_limit_s}, {"max_iterations", max_iterations},
                      {"seed", seed}};
  // Absent without smoothing, so older manifests keep their hash.
  if (smooth) {
    j["smooth"] = {{"shortcut", smooth->shortcut},
                   {"shortcut_time", smooth->shortcuts.time_budget_s},
                   {"refine", smooth->refine},
                   {"max_time_increase", smooth->refinement.max_time_increase}};
  }
  return j;
}

std::uint64_t Manifest::hash() const {
  const std::string text = canonical().dump();
  // Any good 64-bit hash of bytes does; the bundle checksum is the one the project already has.
  return bundleChecksum(text.data(), text.size());
}

namespace {

Manifest parseManifestNodes(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  YAML::Node document;
  try {
    document = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, fmt::format("line {}, column {}", e.mark.line + 1, e.mark.column + 1), "YAML syntax error: " + e.msg);
  }
  const Node root{document, source, ""};
  expectOnlyKeys(root, {"name", "scenarios", "planners", "trials", "time_limit_s", "max_iterations", "seed", "smooth"});

  Manifest m;
  m.source = source;
  m.name = required(root, "name").field().text();
  m.scenarios = parseScenarios(required(root, "scenarios"), base_dir);
  m.planners = parsePlanners(required(root, "planners"));
  m.trials = static_cast<int>(integer(required(root, "trials"), 1));
  const Node time_limit = required(root, "time_limit_s");
  m.time_limit_s = time_limit.field().number();
  if (m.time_limit_s <= 0.0) time_limit.fail("must be positive");
  if (const Node n = root.child("max_iterations"); n.present()) m.max_iterations = integer(n, 1);
  m.seed = integer(required(root, "seed"), 0);
  if (const Node smooth = root.child("smooth"); smooth.present()) m.smooth = parseSmoothing(smooth);
  return m;
}

}  // namespace

Manifest parseManifest(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  return withYamlErrorsAsInputErrors(source, [&] { return parseManifestNodes(yaml_text, source, base_dir); });
}

Manifest loadManifest(const std::string& path) {
  return parseManifest(readTextFile(path, "manifest"), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace bboe
