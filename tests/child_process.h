#pragma once
// Running the bboe executable from a test: start it with its output in a log file, wait for it,
// or kill it.

#include <sys/types.h>

#include <string>
#include <vector>

namespace bboe::test {

class ChildProcess {
 public:
  // Starts `argv[0]` with `argv`, stdout and stderr appended to `log_file`.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_file);
  ~ChildProcess();  // kills and reaps a child still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The exit code; -signal when a signal ended it.
  int wait();
  void kill(int signal);

 private:
  pid_t pid_ = -1;
};

// Runs to completion; returns the exit code.
int runToCompletion(const std::vector<std::string>& argv, const std::string& log_file);

}  // namespace bboe::test
