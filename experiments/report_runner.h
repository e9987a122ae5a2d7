#pragma once
// `bboe report`: runs experiments/report/report.py with the system interpreter (/usr/bin/python3,
// which sees Debian's python3-matplotlib). The script is found at the absolute path of the
// source tree this executable was built from (compile definition BBOE_REPORT_SCRIPT).

#include <string>
#include <vector>

namespace bboe {

std::string reportScriptPath();

// Returns the script's exit status; its output goes straight to ours.
// Several results folders make one report (the claims need the main results, the ablations and
// the official rerun together).
int runReport(const std::vector<std::string>& results_dirs, const std::string& out_dir);

}  // namespace bboe
