// The bboe-solution/1 JSON reader.
#include <nlohmann/json.hpp>

#include "framework/core/input_error.h"
#include "framework/solution/solution.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // loadSolution's own JSON step: nlohmann refuses malformed text (no exception here).
  const nlohmann::json j = nlohmann::json::parse(bboe::fuzz::text(data, size), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;
  try {
    bboe::solutionFromJson(j, "fuzz.json");
  } catch (const bboe::InputError&) {
  }
  return 0;
}
