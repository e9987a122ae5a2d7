#pragma once
// A whole input file as text.

#include <fstream>
#include <sstream>
#include <string>

#include "framework/core/input_error.h"

namespace bboe {

// Throws InputError(path, "", "cannot open the <what>") when the file cannot be read.
inline std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace bboe
