#include "framework/scenario/yaml_field.h"

#include <cmath>

#include <fmt/format.h>

namespace bboe {

YamlField::YamlField(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

YamlField YamlField::parseDocument(const std::string& text, const std::string& source) {
  try {
    return YamlField(YAML::Load(text), source);
  } catch (const YAML::ParserException& e) {
    // yaml-cpp counts lines and columns from 0; editors count from 1.
    throw InputError(source, fmt::format("line {}, column {}", e.mark.line + 1, e.mark.column + 1),
                     "YAML syntax error: " + e.msg);
  }
}

InputError YamlField::error(const std::string& message) const {
  // A node looked up under a key that is not there has no mark (yaml-cpp throws for it).
  if (!node_.IsDefined()) return InputError(source_, path_, message);
  const YAML::Mark mark = node_.Mark();
  if (mark.is_null()) return InputError(source_, path_, message);
  return InputError(source_, path_, fmt::format("{} (line {})", message, mark.line + 1));
}

void YamlField::expectMap() const {
  if (!node_.IsMap()) fail("expected a map of key: value");
}

std::optional<YamlField> YamlField::optional(const std::string& key) const {
  expectMap();
  const YAML::Node& map = node_;  // const: a missing key must not be inserted
  const YAML::Node child = map[key];
  if (!child || child.IsNull()) return std::nullopt;
  return YamlField(child, source_, path_.empty() ? key : path_ + "." + key);
}

YamlField YamlField::operator[](const std::string& key) const {
  std::optional<YamlField> child = optional(key);
  if (!child) {
    const std::string child_path = path_.empty() ? key : path_ + "." + key;
    throw YamlField(node_, source_, child_path).error("required key is missing");
  }
  return *child;
}

std::vector<YamlField> YamlField::elements() const {
  if (!node_.IsSequence()) fail("expected a list");
  std::vector<YamlField> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], source_, fmt::format("{}[{}]", path_, i));
  }
  return out;
}

std::vector<std::pair<std::string, YamlField>> YamlField::entries() const {
  expectMap();
  std::vector<std::pair<std::string, YamlField>> out;
  for (const auto& item : node_) {
    const std::string key = item.first.as<std::string>();
    out.emplace_back(key, YamlField(item.second, source_, path_.empty() ? key : path_ + "." + key));
  }
  return out;
}

double YamlField::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  double value = 0.0;
  try {
    value = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail(fmt::format("expected a number, got \"{}\"", node_.Scalar()));
  }
  if (!std::isfinite(value)) fail(fmt::format("{} is not a finite number", value));
  return value;
}

std::string YamlField::text() const {
  if (!node_.IsScalar()) fail("expected a text value");
  return node_.Scalar();
}

std::vector<double> YamlField::numbers(std::optional<std::size_t> length) const {
  const std::vector<YamlField> items = elements();
  if (length && items.size() != *length) fail(fmt::format("expected {} numbers, got {}", *length, items.size()));
  std::vector<double> values;
  values.reserve(items.size());
  for (const YamlField& item : items) values.push_back(item.number());
  return values;
}

}  // namespace bboe
