#pragma once
// Planner parameters, declared once (name, field, range, documentation) in the manner of
// OMPL's declareParam. The declaration drives `--param key=value`, manifests, `bboe list`
// and the parameters recorded with every result.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace bboe {

struct ParamSpec {
  std::string name;
  std::string doc;
  std::variant<double*, int*, bool*, std::string*> field;
  double min = 0.0;  // ranges apply to the numeric kinds
  double max = 0.0;
  std::vector<std::string> choices;  // the values a std::string field may take

  std::string typeName() const;
  std::string valueText() const;
  std::string rangeText() const;
};

class ParamSet {
 public:
  ParamSet() = default;
  // The fields must outlive the set (they are the owning planner's Options members).
  ParamSet(const ParamSet&) = delete;
  ParamSet& operator=(const ParamSet&) = delete;

  void declare(std::string name, double* field, double min, double max, std::string doc);
  void declare(std::string name, int* field, int min, int max, std::string doc);
  void declare(std::string name, bool* field, std::string doc);
  // One of a fixed set of names, e.g. queue_key in {d_h, g_d_h}.
  void declare(std::string name, std::string* field, std::vector<std::string> choices, std::string doc);

  // Parses and range-checks; throws InputError(source, name, ...) for an unknown name, a
  // malformed value or one out of range.
  void set(const std::string& name, const std::string& text, const std::string& source = "--param");
  void set(const std::string& name, const nlohmann::json& value, const std::string& source);
  bool has(const std::string& name) const { return find(name) != nullptr; }

  const std::vector<ParamSpec>& specs() const { return specs_; }
  nlohmann::json values() const;
  // The source of the last set() of a parameter since forgetSources(): the user's settings,
  // for checks that depend on the problem (Planner::checkParams). nullptr when not set.
  const std::string* setBy(const std::string& name) const;
  // After a planner's own defaults: they are not the user's settings.
  void forgetSources() { set_by_.clear(); }
  // "k_bias, N, theta": for messages.
  std::string names() const;

 private:
  const ParamSpec* find(const std::string& name) const;
  std::vector<ParamSpec> specs_;
  std::vector<std::pair<std::string, std::string>> set_by_;  // (name, source), in order
};

}  // namespace bboe
