#pragma once
// The bundle file format, version 1 (little-endian, no padding):
//
//   char[8]  magic "BBOEEDGE"
//   u32      format version (1)
//   u32      endianness tag 0x01020304 (reads 0x04030201 on a big-endian host)
//   u32      system name length L, then L bytes of name
//   u64      System::parameterHash()
//   f64      dt
//   u32      state dimension S, u32 control dimension C
//   u64      edge count n, u64 total trajectory steps T
//   payload: f64[(S-3) n] start_free, f64[S n] end, f64[C n] control, u32[n] steps,
//            f32[S T] trajectory (the BundleColumns arrays, in that order)
//   u64      checksum (checksum.h, "FNV-1a-64x4") of every byte before it
//
// A file is read with one read into a buffer. Anything wrong (magic, version, endianness,
// size, checksum, another system, other parameters) throws InputError(path, field, ...).

#include <cstdint>
#include <string>

#include "framework/bundle/bundle_columns.h"
#include "framework/bundle/edge_bundle.h"
#include "systems/system.h"

namespace bboe {

inline constexpr std::uint32_t kBundleFormatVersion = 1;

struct BundleFileContents {
  BundleIdentity identity;
  BundleColumns columns;
  std::uint64_t stored_checksum = 0;
  std::uint64_t computed_checksum = 0;
  std::size_t file_bytes = 0;
  bool checksumMatches() const { return stored_checksum == computed_checksum; }
};

enum class ChecksumPolicy { kRequireMatch, kReport };

// Reads and checks the framing of a file for any system. With kReport a checksum mismatch is
// left for the caller to report (bboe bundle info); every other defect throws.
BundleFileContents readBundleFile(const std::string& path, ChecksumPolicy policy = ChecksumPolicy::kRequireMatch);

// The whole file's bytes; saveBundle writes them atomically (temporary file, then rename).
std::string serializeBundle(const BundleIdentity& identity, const BundleColumns& columns);
void saveBundle(const EdgeBundle& bundle, const std::string& path);

// Reads a bundle made for `system`; refuses one for another system or other parameters.
EdgeBundle loadBundle(const std::string& path, const System& system);

}  // namespace bboe
