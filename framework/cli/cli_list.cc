#include <fmt/core.h>

#include "framework/cli/cli_context.h"
#include "systems/system_registry.h"

namespace bboe {

void addListCommand(CLI::App& app, CliContext& ctx) {
  CLI::App* cmd = app.add_subcommand("list", "List the registered systems, strategies and planners with their parameters");
  cmd->callback(guarded(ctx, [&ctx] {
    fmt::print("systems:\n");
    for (const SystemEntry& e : ctx.systems->entries()) {
      std::string aliases;
      for (const std::string& a : e.aliases) aliases += (aliases.empty() ? "" : ", ") + a;
      fmt::print("  {:<18} {}{}\n", e.name, e.summary, aliases.empty() ? "" : " (alias: " + aliases + ")");
    }
    return 0;
  }));
}

}  // namespace bboe
