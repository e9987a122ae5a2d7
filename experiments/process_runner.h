#pragma once
// Runs another program to completion, without a shell in between: arguments with spaces or
// quotes arrive unchanged.

#include <string>
#include <vector>

namespace bboe {

// argv[0] is the program's path. Returns its exit code (1 when it died of a signal); throws
// InputError(argv[0], ...) when it cannot be started.
int runProcess(const std::vector<std::string>& argv);

// The path of the running executable (/proc/self/exe), for re-running `bboe` itself.
std::string currentExecutable();

}  // namespace bboe
