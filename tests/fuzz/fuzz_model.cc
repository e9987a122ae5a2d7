// The robot model YAML reader, over every built-in system.
#include "framework/core/input_error.h"
#include "systems/system_registry.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the system; the rest is its model file.
  const auto& entries = bboe::systemRegistry().entries();
  const std::string& system = entries[data[0] % entries.size()].name;
  const std::string path = bboe::fuzz::asFile(data + 1, size - 1, ".yaml");
  try {
    bboe::systemRegistry().makeFromModelFile(system, path);
  } catch (const bboe::InputError&) {
  }
  return 0;
}
