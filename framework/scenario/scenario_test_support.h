#pragma once
// Shared by the scenario tests: a malformed scenario text and the field its error must name.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "systems/system_registry.h"

namespace bboe::testing {

struct BadInput {
  std::string description;
  std::string text;
  std::string field;
};

// `text` with its first `from` replaced by `to`; fails the test when `from` is missing.
inline std::string replacedIn(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.replace(at, from.size(), to);
}

// Each text is refused with one InputError naming "bad.yaml" and the case's field.
inline void expectEachNamesItsFileAndField(const std::vector<BadInput>& cases) {
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.description);
    try {
      parseScenario(c.text, "bad.yaml", systemRegistry());
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml");
      EXPECT_EQ(e.field(), c.field);
      EXPECT_NE(std::string(e.what()).find("bad.yaml: " + c.field), std::string::npos) << e.what();
    }
  }
}

}  // namespace bboe::testing
