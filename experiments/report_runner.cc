#include "experiments/report_runner.h"

#include <filesystem>

#include "experiments/process_runner.h"
#include "framework/core/input_error.h"

namespace bboe {

std::string reportScriptPath() { return BBOE_REPORT_SCRIPT; }

int runReport(const std::vector<std::string>& results_dirs, const std::string& out_dir) {
  const std::string interpreter = "/usr/bin/python3";
  const std::string script = reportScriptPath();
  for (const std::string& dir : results_dirs) {
    if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / "results.db")) {
      throw InputError(dir, "results.db", "no results database here (run `bboe sweep` first)");
    }
  }
  if (!std::filesystem::is_regular_file(script)) throw InputError(script, "", "the report script is missing (moved source tree?)");
  std::vector<std::string> command{interpreter, script};
  command.insert(command.end(), results_dirs.begin(), results_dirs.end());
  command.insert(command.end(), {"--out", out_dir});
  return runProcess(command);
}

}  // namespace bboe
