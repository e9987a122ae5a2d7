#pragma once
// A whole input file as text.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "framework/core/input_error.h"

namespace bboe {

// Throws InputError(path, "", "cannot open the <what>") when the file cannot be read, and says
// so when the path is a folder (which std::ifstream would read as empty text).
inline std::string readTextFile(const std::string& path, const std::string& what) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path, "", "is a folder, not a " + what + " file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace bboe
