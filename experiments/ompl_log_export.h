#pragma once
// `bboe export DIR --ompl-log FILE`: the sweep's results as OMPL benchmark log files (the format
// ompl_benchmark_statistics.py parses, doc/markdown/benchmark.md of OMPL). A log holds one
// experiment, so a database with several scenarios gives one file per scenario:
// FILE itself when there is one, else FILE's stem + "_<scenario>" + its extension.

#include <string>
#include <vector>

namespace bboe {

// Returns the files written. Throws InputError(DIR, "results.db") when there is no database.
std::vector<std::string> exportOmplLogs(const std::string& results_dir, const std::string& log_file);

}  // namespace bboe
