#include "systems/model_reader.h"

#include <cmath>

#include <fmt/format.h>

#include "framework/core/input_error.h"

namespace bboe {

namespace {
// Far beyond any bundle edge; keeps the step counts exactly representable as int.
constexpr double kMaxEdgeSteps = 1e6;
}  // namespace

ModelReader::ModelReader(YAML::Node model, std::string source) : model_(std::move(model)), source_(std::move(source)) {
  if (!model_.IsMap()) fail("", "a model must be a YAML map of key: value");
}

void ModelReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(source_, key, message);
}

YAML::Node ModelReader::required(const std::string& key) const {
  const YAML::Node node = model_[key];
  if (!node || node.IsNull()) fail(key, "required key is missing");
  return node;
}

double ModelReader::toNumber(const YAML::Node& node, const std::string& key, NumberRange range) const {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number");
  }
  if (!std::isfinite(value)) fail(key, fmt::format("{} is not a finite number", value));
  if (range == NumberRange::kNonNegative && value < 0.0) fail(key, fmt::format("{} is negative", value));
  if (range == NumberRange::kPositive && value <= 0.0) fail(key, fmt::format("{} is not positive", value));
  return value;
}

double ModelReader::number(const std::string& key, NumberRange range) const {
  const YAML::Node node = required(key);
  if (!node.IsScalar()) fail(key, "expected a number");
  return toNumber(node, key, range);
}

std::vector<double> ModelReader::numbers(const std::string& key, std::size_t length, NumberRange range) const {
  const YAML::Node node = required(key);
  if (!node.IsSequence() || node.size() != length) {
    fail(key, fmt::format("expected a list of {} numbers", length));
  }
  std::vector<double> values;
  values.reserve(length);
  for (const YAML::Node& item : node) values.push_back(toNumber(item, key, range));
  return values;
}

std::pair<double, double> ModelReader::interval(const std::string& lower_key, const std::string& upper_key) const {
  const double lower = number(lower_key);
  const double upper = number(upper_key);
  if (lower > upper) fail(lower_key, fmt::format("{} exceeds {} = {}", lower, upper_key, upper));
  return {lower, upper};
}

std::string ModelReader::text(const std::string& key) const {
  const YAML::Node node = required(key);
  if (!node.IsScalar()) fail(key, "expected a string");
  return node.Scalar();
}

bool ModelReader::has(const std::string& key) const {
  const YAML::Node node = model_[key];
  return node && !node.IsNull();
}

std::vector<std::vector<double>> ModelReader::numberLists(const std::string& key, std::size_t count) const {
  const YAML::Node node = required(key);
  if (!node.IsSequence() || node.size() != count) fail(key, fmt::format("expected {} lists of numbers", count));
  std::vector<std::vector<double>> lists;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string item_key = fmt::format("{}[{}]", key, i);
    if (!node[i].IsSequence() || node[i].size() == 0) fail(item_key, "expected a non-empty list of numbers");
    std::vector<double> values;
    for (const YAML::Node& item : node[i]) values.push_back(toNumber(item, item_key, NumberRange::kAny));
    lists.push_back(std::move(values));
  }
  return lists;
}

void ModelReader::expectText(const std::string& key, const std::string& expected) const {
  if (text(key) != expected) fail(key, fmt::format("expected \"{}\"", expected));
}

void readSharedModelValues(const ModelReader& model, SystemDescription& description) {
  // Set by the registry only, for a system asked for by its dynobench type (a model file that
  // names it is refused as an unknown key): the system then carries that name.
  if (model.has("dynobench_type")) description.name = model.text("dynobench_type");
  description.dt = model.number("dt", NumberRange::kPositive);

  const std::vector<double> steps = model.numbers("edge_duration_steps", 2, NumberRange::kPositive);
  for (double s : steps) {
    if (s != std::floor(s)) model.fail("edge_duration_steps", fmt::format("{} is not a whole number of steps", s));
    if (s > kMaxEdgeSteps) model.fail("edge_duration_steps", fmt::format("{} exceeds {} steps", s, kMaxEdgeSteps));
  }
  if (steps[0] > steps[1]) model.fail("edge_duration_steps", "min exceeds max");
  description.min_edge_steps = static_cast<int>(steps[0]);
  description.max_edge_steps = static_cast<int>(steps[1]);

  const int dim = description.state_dim;
  const std::vector<double> weights =
      model.numbers("distance_weights", static_cast<std::size_t>(dim - 1), NumberRange::kNonNegative);
  description.distance_weights.resize(dim);
  description.distance_weights[0] = weights[0];  // x and y share the position weight
  for (int i = 1; i < dim; ++i) description.distance_weights[i] = weights[i - 1];

  if (model.has("bundle_edges")) {
    const double edges = model.number("bundle_edges", NumberRange::kPositive);
    if (edges != std::floor(edges) || edges > 1e8) model.fail("bundle_edges", fmt::format("{} is not a whole number up to 1e8", edges));
    description.bundle_edges = static_cast<std::size_t>(edges);
  }
  if (model.has("bundle_extreme_fractions")) {
    constexpr int kPoseComponents = 3;  // x, y, yaw: every other component has a share
    description.bundle_extreme_fractions = model.numbers(
        "bundle_extreme_fractions", static_cast<std::size_t>(dim - kPoseComponents), NumberRange::kNonNegative);
    for (const double f : description.bundle_extreme_fractions) {
      if (f > 1.0) model.fail("bundle_extreme_fractions", fmt::format("{} is not a share between 0 and 1", f));
    }
  }
  if (model.has("integrator")) {
    const std::string integrator = model.text("integrator");
    if (integrator != "rk4" && integrator != "euler") model.fail("integrator", "expected rk4 or euler");
    description.integrator = integrator == "euler" ? Integrator::kEuler : Integrator::kRk4;
  }
  if (model.has("action_grid")) {
    description.action_grid = model.numberLists("action_grid", static_cast<std::size_t>(description.control_dim));
    if (const auto problem = actionGridProblem(description.action_grid, description.control_bounds)) {
      model.fail("action_grid", *problem);
    }
  }
}

}  // namespace bboe
