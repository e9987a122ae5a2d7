#pragma once
// Checked access to a nested YAML document that remembers where each value sits, so that every
// bad value throws InputError(source, "environment.obstacles[3].size", ...) pointing at it.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "framework/core/input_error.h"
#include "framework/core/yaml_errors.h"

namespace bboe {

class YamlField {
 public:
  YamlField(YAML::Node node, std::string source, std::string path = "");

  // Parses a whole document; a syntax error throws InputError naming the line and column.
  static YamlField parseDocument(const std::string& text, const std::string& source);

  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }

  // A required key of a map.
  YamlField operator[](const std::string& key) const;
  // An optional key of a map; nullopt when absent or null.
  std::optional<YamlField> optional(const std::string& key) const;

  // The elements of a required list.
  std::vector<YamlField> elements() const;
  bool isList() const { return node_.IsSequence(); }
  // The keys and values of a map, in file order.
  std::vector<std::pair<std::string, YamlField>> entries() const;

  double number() const;  // finite
  std::string text() const;
  // A list of finite numbers; `length` (when given) is the required count.
  std::vector<double> numbers(std::optional<std::size_t> length = std::nullopt) const;

  // An InputError at this field, with its line in the file when known.
  InputError error(const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const { throw error(message); }

 private:
  void expectMap() const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

}  // namespace bboe
