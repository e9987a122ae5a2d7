#include "experiments/report_runner.h"

#include <filesystem>

#include "experiments/process_runner.h"
#include "framework/core/input_error.h"

namespace bboe {

std::string reportScriptPath() { return BBOE_REPORT_SCRIPT; }

int runReport(const std::string& results_dir, const std::string& out_dir) {
  const std::string interpreter = "/usr/bin/python3";
  const std::string script = reportScriptPath();
  if (!std::filesystem::is_regular_file(std::filesystem::path(results_dir) / "results.db")) {
    throw InputError(results_dir, "results.db", "no results database here (run `bboe sweep` first)");
  }
  if (!std::filesystem::is_regular_file(script)) throw InputError(script, "", "the report script is missing (moved source tree?)");
  return runProcess({interpreter, script, results_dir, "--out", out_dir});
}

}  // namespace bboe
