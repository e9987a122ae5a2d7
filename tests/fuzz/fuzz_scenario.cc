// The scenario YAML parser (dynobench problems plus our extensions), CGAL world included.
#include "framework/core/input_error.h"
#include "framework/scenario/scenario.h"
#include "systems/system_registry.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    bboe::parseScenario(bboe::fuzz::text(data, size), "fuzz.yaml", bboe::systemRegistry());
  } catch (const bboe::InputError&) {
  }
  return 0;
}
