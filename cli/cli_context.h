#pragma once

#include <cstdint>
// What every `bboe` subcommand shares. Each command file adds its subcommand(s) to the app and
// reports through exit codes: 0 success, 1 ran but no (valid) solution, 2 bad input.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace bboe {

class SystemRegistry;

struct CliContext {
  const SystemRegistry* systems = nullptr;
  int threads = 0;  // --threads, global; 0 means all cores
  int exit_code = 0;
};

// A finite number > 0: CLI::PositiveNumber lets NaN and infinity through.
CLI::Validator finitePositive();
// A whole number >= minimum. Checked on the text before CLI11 converts it, whose own messages
// name ranges of doubles ("not in range 0.000000 to 1.797693e+308") or miscount a negative value.
CLI::Validator wholeNumberAtLeast(std::uint64_t minimum);

// Wraps a command body: InputError becomes "error: <file>: <field>: <message>" and exit 2.
std::function<void()> guarded(CliContext& ctx, std::function<int()> body);

// Each adds its subcommand(s); listed once in cli_app.cc.
void addListCommand(CLI::App& app, CliContext& ctx);
void addScenarioCommands(CLI::App& app, CliContext& ctx);
void addValidateCommand(CLI::App& app, CliContext& ctx);
void addBundleCommands(CLI::App& app, CliContext& ctx);
void addPlanCommand(CLI::App& app, CliContext& ctx);
void addBenchCommand(CLI::App& app, CliContext& ctx);
void addSmoothCommand(CLI::App& app, CliContext& ctx);
void addExperimentCommands(CLI::App& app, CliContext& ctx);
void addClusterCommands(CLI::App& app, CliContext& ctx);
void addDynobenchCommands(CLI::App& app, CliContext& ctx);
// `bboe export SOLUTION --dynobench OUT`, beside the OMPL-log export of a sweep.
int exportDynobench(const std::string& solution_path, const std::string& out_path, CliContext& ctx);

// Parses argv and runs the chosen subcommand; returns the process exit code.
int runCli(int argc, char** argv);

}  // namespace bboe
