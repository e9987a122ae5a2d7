// writeFileAtomically (declared in solution.h): POSIX calls, because std::filesystem offers
// neither fsync nor a unique temporary file in a chosen directory.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "framework/core/input_error.h"
#include "framework/solution/solution.h"

namespace bboe {

namespace {

[[noreturn]] void failWithErrno(const std::string& path, const char* what) {
  throw InputError(path, "", std::string(what) + ": " + std::strerror(errno));
}

// Owns the temporary file until it has been renamed into place; removes it on any failure.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& target) : name_(target + ".tmp.XXXXXX") {
    std::vector<char> pattern(name_.begin(), name_.end());
    pattern.push_back('\0');
    fd_ = ::mkstemp(pattern.data());
    if (fd_ < 0) failWithErrno(target, "cannot create a temporary file beside it");
    name_.assign(pattern.data());
  }
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(name_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  void writeAll(const std::string& content, const std::string& target) {
    // mkstemp creates 0600; a result file should be as readable as any other.
    if (::fchmod(fd_, 0644) != 0) failWithErrno(target, "cannot set permissions");
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        failWithErrno(target, "cannot write");
      }
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd_) != 0) failWithErrno(target, "cannot flush to disk");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) failWithErrno(target, "cannot close");
  }

  void renameTo(const std::string& target) {
    if (::rename(name_.c_str(), target.c_str()) != 0) failWithErrno(target, "cannot rename the temporary file");
    committed_ = true;
  }

 private:
  std::string name_;
  int fd_ = -1;
  bool committed_ = false;
};

// Makes the rename itself durable; best effort, as some file systems refuse fsync on directories.
void syncDirectoryOf(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  TemporaryFile temporary(path);
  temporary.writeAll(content, path);
  temporary.renameTo(path);
  syncDirectoryOf(path);
}

}  // namespace bboe
