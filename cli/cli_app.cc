#include <fmt/core.h>
#include <tbb/global_control.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <thread>

#include "cli/cli_context.h"
#include "framework/core/input_error.h"
#include "strategies/plugins.h"
#include "systems/system_registry.h"

namespace bboe {

std::function<void()> guarded(CliContext& ctx, std::function<int()> body) {
  return [&ctx, body = std::move(body)] {
    try {
      ctx.exit_code = body();
    } catch (const InputError& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      ctx.exit_code = 2;
    } catch (const std::exception& e) {
      // What the surroundings refuse (a database that cannot be opened, a file system error):
      // one line and exit 2, as for bad input, never a crash. Committed results stay as they are.
      fmt::print(stderr, "error: {}\n", e.what());
      ctx.exit_code = 2;
    }
  };
}

CLI::Validator finitePositive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value <= 0.0) {
          return "must be a finite number > 0, got " + text;
        }
        return "";
      },
      "FINITE > 0");
}

CLI::Validator wholeNumberAtLeast(std::uint64_t minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end || value < minimum) {
          return fmt::format("must be a whole number >= {}, got {}", minimum, text);
        }
        return "";
      },
      fmt::format("WHOLE >= {}", minimum));
}

int runCli(int argc, char** argv) {
  CliContext ctx;
  ctx.systems = &systemRegistry();

  CLI::App app{"BBoE: kinodynamic motion planning with bundles of edges"};
  app.require_subcommand(1);
  // Subcommands pass the options they do not know up to here, so --threads works before the
  // subcommand and after it.
  app.fallthrough();
  app.add_option("--threads", ctx.threads, "Worker threads for TBB-parallel work (0: all cores)")
      ->check(wholeNumberAtLeast(0));
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins, "Shared library whose planners, strategies or systems to register (repeatable)");

  addListCommand(app, ctx);
  addScenarioCommands(app, ctx);
  addValidateCommand(app, ctx);
  addBundleCommands(app, ctx);
  addPlanCommand(app, ctx);
  addBenchCommand(app, ctx);
  addSmoothCommand(app, ctx);
  addExperimentCommands(app, ctx);
  addClusterCommands(app, ctx);
  addDynobenchCommands(app, ctx);

  std::unique_ptr<tbb::global_control> thread_limit;
  // Before any subcommand runs, so that `list`, `plan` and `sweep` see the plug-ins' entries.
  app.parse_complete_callback([&] {
    for (const std::string& plugin : plugins) loadPlugin(plugin);
    if (ctx.threads > 0) {
      thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                          static_cast<std::size_t>(ctx.threads));
    }
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {  // a plug-in that cannot be loaded
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  return ctx.exit_code;
}

}  // namespace bboe
