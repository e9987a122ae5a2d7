#pragma once
// Creating output folders with a message that names the folder.

#include <filesystem>
#include <system_error>

#include "framework/core/input_error.h"

namespace bboe {

// Throws InputError(path, "", "cannot create the folder: <reason>"), e.g. below a regular file.
inline void createDirectories(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw InputError(path.string(), "", "cannot create the folder: " + error.message());
}

}  // namespace bboe
