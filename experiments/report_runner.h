#pragma once
// `bboe report`: runs experiments/report/report.py with the system interpreter (/usr/bin/python3,
// which sees Debian's python3-matplotlib). The script is found at the absolute path of the
// source tree this executable was built from (compile definition BBOE_REPORT_SCRIPT).

#include <string>

namespace bboe {

std::string reportScriptPath();

// Returns the script's exit status; its output goes straight to ours.
int runReport(const std::string& results_dir, const std::string& out_dir);

}  // namespace bboe
