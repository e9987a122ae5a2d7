// The binary bundle file reader: framing, identity and columns. Checksums are reported, not
// required, so mutated payloads reach the column checks instead of stopping at the checksum.
#include "framework/bundle/bundle_file.h"
#include "framework/core/input_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bboe::fuzz::asFile(data, size, ".bboe");
  try {
    bboe::readBundleFile(path, bboe::ChecksumPolicy::kReport);
  } catch (const bboe::InputError&) {
  }
  return 0;
}
