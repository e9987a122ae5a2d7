// The experiment manifest parser (scenario files, random families, planner grids, smoothing).
#include "experiments/manifest.h"
#include "framework/core/input_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    bboe::parseManifest(bboe::fuzz::text(data, size), "fuzz.yaml", BBOE_SOURCE_DIR "/experiments");
  } catch (const bboe::InputError&) {
  }
  return 0;
}
