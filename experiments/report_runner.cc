#include "experiments/report_runner.h"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <vector>

#include "framework/core/input_error.h"

extern char** environ;

namespace bboe {

std::string reportScriptPath() { return BBOE_REPORT_SCRIPT; }

int runReport(const std::string& results_dir, const std::string& out_dir) {
  const std::string interpreter = "/usr/bin/python3";
  const std::string script = reportScriptPath();
  if (!std::filesystem::is_regular_file(std::filesystem::path(results_dir) / "results.db")) {
    throw InputError(results_dir, "results.db", "no results database here (run `bboe sweep` first)");
  }
  if (!std::filesystem::is_regular_file(script)) throw InputError(script, "", "the report script is missing (moved source tree?)");
  std::vector<std::string> args = {interpreter, script, results_dir, "--out", out_dir};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // No shell in between: paths with spaces or quotes reach the script unchanged.
  pid_t pid = 0;
  if (posix_spawn(&pid, interpreter.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw InputError(interpreter, "", "cannot start the system Python interpreter");
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace bboe
