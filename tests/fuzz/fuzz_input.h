#pragma once
// What every fuzz target shares: the bytes as text, or as a file for the parsers that read
// paths, and the rule that a parser may refuse its input (InputError) but never crash.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace bboe::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

// One file per process, rewritten for every input.
inline std::string asFile(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string path = "/tmp/bboe-fuzz-" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace bboe::fuzz
