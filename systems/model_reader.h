#pragma once
// Checked access to a system's model YAML (dynobench keys plus BBoE's extensions).
// Every bad value throws InputError(source, key, message), so a user sees which key to fix.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "systems/system.h"

namespace bboe {

enum class NumberRange { kAny, kNonNegative, kPositive };

class ModelReader {
 public:
  ModelReader(YAML::Node model, std::string source);

  const std::string& source() const { return source_; }

  // A required finite number within `range`.
  double number(const std::string& key, NumberRange range = NumberRange::kAny) const;
  // A required list of exactly `length` finite numbers, each within `range`.
  std::vector<double> numbers(const std::string& key, std::size_t length,
                              NumberRange range = NumberRange::kAny) const;
  // Two required numbers forming [lower, upper]; lower > upper is refused.
  std::pair<double, double> interval(const std::string& lower_key, const std::string& upper_key) const;
  // A required string.
  std::string text(const std::string& key) const;
  bool has(const std::string& key) const;
  // A required list of `count` non-empty lists of finite numbers.
  std::vector<std::vector<double>> numberLists(const std::string& key, std::size_t count) const;
  // A required string that must equal `expected` (e.g. dynamics or shape names).
  void expectText(const std::string& key, const std::string& expected) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node required(const std::string& key) const;
  double toNumber(const YAML::Node& node, const std::string& key, NumberRange range) const;

  YAML::Node model_;
  std::string source_;
};

// Reads what every system shares: dt, edge_duration_steps, distance_weights and the optional
// bundle_edges and action_grid. dynobench lists one weight for (x, y) and one for each further component; they
// are expanded to one per component. description.state_dim and the control bounds must
// already be set (the action grid must lie within them).
void readSharedModelValues(const ModelReader& model, SystemDescription& description);

}  // namespace bboe
