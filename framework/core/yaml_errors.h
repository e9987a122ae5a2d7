#pragma once
// yaml-cpp's own exceptions, met while a parser reads nodes, as InputError.

#include <string>

#include <yaml-cpp/yaml.h>

#include "framework/core/input_error.h"

namespace bboe {

// Runs a parse over YAML nodes, turning what yaml-cpp itself throws while the parse reads them
// (a key that is a list, a scalar read as a map) into InputError(source, ...): a parser of user
// files throws nothing else.
template <typename Parse>
auto withYamlErrorsAsInputErrors(const std::string& source, Parse&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.is_null() ? "" : "line " + std::to_string(e.mark.line + 1), "unreadable YAML: " + e.msg);
  }
}

}  // namespace bboe
