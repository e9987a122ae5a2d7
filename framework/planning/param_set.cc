#include "framework/planning/param_set.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>

#include <charconv>
#include <cmath>

#include "framework/core/input_error.h"

namespace bboe {

std::string ParamSpec::typeName() const {
  return std::visit([](auto* f) -> std::string {
    using T = std::remove_pointer_t<decltype(f)>;
    if constexpr (std::is_same_v<T, double>) return "real";
    if constexpr (std::is_same_v<T, int>) return "int";
    if constexpr (std::is_same_v<T, std::string>) return "choice";
    return "bool";
  }, field);
}

std::string ParamSpec::valueText() const {
  return std::visit([](auto* f) -> std::string {
    using T = std::remove_pointer_t<decltype(f)>;
    if constexpr (std::is_same_v<T, bool>) return *f ? "true" : "false";
    else if constexpr (std::is_same_v<T, std::string>) return *f;
    else return fmt::format("{}", *f);
  }, field);
}

std::string ParamSpec::rangeText() const {
  if (std::holds_alternative<bool*>(field)) return "{false, true}";
  if (std::holds_alternative<std::string*>(field)) return fmt::format("{{{}}}", fmt::join(choices, ", "));
  return fmt::format("[{}, {}]", min, max);
}

void ParamSet::declare(std::string name, double* field, double min, double max, std::string doc) {
  specs_.push_back({std::move(name), std::move(doc), field, min, max});
}
void ParamSet::declare(std::string name, int* field, int min, int max, std::string doc) {
  specs_.push_back({std::move(name), std::move(doc), field, static_cast<double>(min), static_cast<double>(max)});
}
void ParamSet::declare(std::string name, bool* field, std::string doc) {
  specs_.push_back({std::move(name), std::move(doc), field, 0.0, 1.0});
}
void ParamSet::declare(std::string name, std::string* field, std::vector<std::string> choices, std::string doc) {
  specs_.push_back({std::move(name), std::move(doc), field, 0.0, 0.0, std::move(choices)});
}

const ParamSpec* ParamSet::find(const std::string& name) const {
  for (const ParamSpec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

void ParamSet::set(const std::string& name, const std::string& text, const std::string& source) {
  const ParamSpec* spec = find(name);
  if (!spec) {
    throw InputError(source, name, specs_.empty() ? "unknown parameter (this planner has none)"
                                                  : "unknown parameter (known: " + names() + ")");
  }
  const auto bad = [&](const std::string& why) { throw InputError(source, name, why); };
  std::visit([&](auto* f) {
    using T = std::remove_pointer_t<decltype(f)>;
    if constexpr (std::is_same_v<T, bool>) {
      if (text == "true" || text == "1") *f = true;
      else if (text == "false" || text == "0") *f = false;
      else bad("expected true or false, got '" + text + "'");
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (std::find(spec->choices.begin(), spec->choices.end(), text) == spec->choices.end()) {
        bad(fmt::format("expected one of {}, got '{}'", spec->rangeText(), text));
      }
      *f = text;
    } else {
      T v{};
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size()) bad(fmt::format("expected a {}, got '{}'", spec->typeName(), text));
      if constexpr (std::is_same_v<T, double>) {
        if (!std::isfinite(v)) bad("must be finite");
      }
      if (v < spec->min || v > spec->max) bad(fmt::format("{} is outside {}", text, spec->rangeText()));
      *f = v;
    }
  }, spec->field);
  std::erase_if(set_by_, [&](const auto& entry) { return entry.first == name; });
  set_by_.emplace_back(name, source);
}

const std::string* ParamSet::setBy(const std::string& name) const {
  for (const auto& [n, source] : set_by_)
    if (n == name) return &source;
  return nullptr;
}

std::string ParamSet::names() const {
  std::string list;
  for (const ParamSpec& s : specs_) list += (list.empty() ? "" : ", ") + s.name;
  return list;
}

void ParamSet::set(const std::string& name, const nlohmann::json& value, const std::string& source) {
  if (value.is_boolean()) return set(name, std::string(value.get<bool>() ? "true" : "false"), source);
  if (value.is_number_integer()) return set(name, std::to_string(value.get<long long>()), source);
  if (value.is_number()) return set(name, fmt::format("{}", value.get<double>()), source);
  if (value.is_string()) return set(name, value.get<std::string>(), source);
  throw InputError(source, name, "expected a number, a boolean or a name");
}

nlohmann::json ParamSet::values() const {
  nlohmann::json j = nlohmann::json::object();
  for (const ParamSpec& s : specs_) std::visit([&](auto* f) { j[s.name] = *f; }, s.field);
  return j;
}

}  // namespace bboe
