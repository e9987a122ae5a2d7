// Placeholder until its owner lands the real subcommand; it registers nothing.
#include "framework/cli/cli_context.h"

namespace bboe {

void addScenarioCommands(CLI::App&, CliContext&) {}

}  // namespace bboe
