#include <fmt/core.h>

#include "cli/cli_context.h"
#include "strategies/registries.h"
#include "strategies/search/tree_search.h"
#include "strategies/selection/edge_selection.h"
#include "systems/system_registry.h"

namespace bboe {

void addListCommand(CLI::App& app, CliContext& ctx) {
  CLI::App* cmd = app.add_subcommand("list", "List the registered systems, strategies and planners with their parameters");
  cmd->callback(guarded(ctx, [&ctx] {
    fmt::print("systems:\n");
    for (const SystemEntry& e : ctx.systems->entries()) {
      std::string aliases;
      for (const std::string& a : e.dynobench_types) aliases += (aliases.empty() ? "" : ", ") + a;
      fmt::print("  {:<22} {}{}\n", e.name, e.summary, aliases.empty() ? "" : " (dynobench: " + aliases + ")");
    }
    fmt::print("\nedge-selection strategies:\n");
    for (const EdgeSelectionEntry& e : edgeSelectionRegistry().entries()) fmt::print("  {:<22} {}\n", e.name, e.summary);
    fmt::print("\ntree directionalities:\n");
    for (const DirectionalityEntry& e : directionalityRegistry().entries()) fmt::print("  {:<22} {}\n", e.name, e.summary);
    fmt::print("\nplanners:\n");
    for (const PlannerEntry& e : plannerRegistry().entries()) {
      fmt::print("  {:<22} {}\n", e.name, e.summary);
      const std::unique_ptr<Planner> planner = e.make();
      for (const ParamSpec& p : planner->params().specs())
        fmt::print("      {:<14} {:<5} {:<10} {:<16} {}\n", p.name, p.typeName(), p.valueText(), p.rangeText(), p.doc);
    }
    return 0;
  }));
}

}  // namespace bboe
