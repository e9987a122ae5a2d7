#pragma once
// Bad input (a file, a field, a value) is reported as one line and exit code 2.

#include <stdexcept>
#include <string>

namespace bboe {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, const std::string& message)
      : std::runtime_error(format(file, field, message)), file_(std::move(file)), field_(std::move(field)) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& file, const std::string& field, const std::string& message) {
    std::string line = file.empty() ? std::string("<input>") : file;
    if (!field.empty()) line += ": " + field;
    return line + ": " + message;
  }
  std::string file_;
  std::string field_;
};

}  // namespace bboe
