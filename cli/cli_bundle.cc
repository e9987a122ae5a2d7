// `bboe bundle generate|info|show`: make, inspect and draw bundles of edges.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "framework/bundle/bundle_file.h"
#include "framework/bundle/bundle_generator.h"
#include "cli/cli_context.h"
#include "framework/core/input_error.h"
#include "framework/drawing/svg.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

struct GenerateArguments {
  std::string system;
  std::string model;
  std::size_t edges = 10000;
  bool edges_given = false;
  std::uint64_t seed = 1;
  std::vector<std::string> control_grid;  // "name=v1,v2,...", one per control, in order
  std::vector<int> duration_steps;        // {min, max}, or empty: the model's
  std::string out;
};

// "v=-1,0.5,1" for control `index` of the system: its values, refused unless the name is that control's.
std::vector<double> parseGridValues(const std::string& spec, std::size_t index, const System& system) {
  const std::vector<std::string>& names = system.description().control_names;
  const std::size_t equals = spec.find('=');
  const std::string name = spec.substr(0, equals);
  if (equals == std::string::npos || index >= names.size() || name != names[index]) {
    throw InputError("--control-grid", spec,
                     fmt::format("expected {}=VALUE,VALUE,... (one list per control, in the order {})",
                                 index < names.size() ? names[index] : "?", fmt::join(names, ", ")));
  }
  std::vector<double> values;
  std::string rest = spec.substr(equals + 1);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string item = rest.substr(0, comma);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty()) throw InputError("--control-grid", name, fmt::format("\"{}\" is not a number", item));
    values.push_back(value);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
  }
  return values;
}

int runGenerate(const GenerateArguments& args, const CliContext& ctx) {
  const std::shared_ptr<const System> system = args.model.empty()
                                                   ? ctx.systems->makeDefault(args.system)
                                                   : ctx.systems->makeFromModelFile(args.system, args.model);
  BundleGenerationOptions options{args.edges, args.seed, {}};
  // The model's share of starts at the speed bounds (the official bundles'), as its default bundle has.
  options.extreme_fractions = system->description().bundle_extreme_fractions;
  if (!args.duration_steps.empty()) {
    options.min_steps = args.duration_steps[0];
    options.max_steps = args.duration_steps[1];
  }
  for (std::size_t c = 0; c < args.control_grid.size(); ++c) {
    options.control_grid.push_back(parseGridValues(args.control_grid[c], c, *system));
  }
  // A grid alone makes the library itself: one edge per combination.
  if (!options.control_grid.empty() && !args.edges_given) options.edges = actionCount(options.control_grid);
  const auto started = std::chrono::steady_clock::now();
  const EdgeBundle bundle = generateBundle(*system, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  saveBundle(bundle, args.out);
  fmt::print("{}: {} edges of {} (seed {}) in {:.3f} s, {:.0f} bytes/edge in memory\n", args.out, bundle.size(),
             system->name(), args.seed, seconds, static_cast<double>(bundle.memoryBytes()) / bundle.size());
  return 0;
}

// The built-in system a file names, when its default model is the one the file was made for.
std::shared_ptr<const System> matchingBuiltin(const BundleIdentity& identity, const CliContext& ctx) {
  if (ctx.systems->find(identity.system_name) == nullptr) return nullptr;
  std::shared_ptr<const System> system = ctx.systems->makeDefault(identity.system_name);
  return system->parameterHash() == identity.parameter_hash ? system : nullptr;
}

int runInfo(const std::string& path, const CliContext& ctx) {
  BundleFileContents file = readBundleFile(path, ChecksumPolicy::kReport);
  const BundleIdentity& id = file.identity;
  const BundleColumns& columns = file.columns;
  const std::size_t n = columns.edge_count;
  const auto [shortest, longest] = std::minmax_element(columns.steps.begin(), columns.steps.end());
  const std::shared_ptr<const System> builtin = matchingBuiltin(id, ctx);

  fmt::print("file:        {} ({} bytes, format version {})\n", path, file.file_bytes, kBundleFormatVersion);
  fmt::print("system:      {} (parameter hash {:016x}: {})\n", id.system_name, id.parameter_hash,
             builtin ? "the built-in model" : "not the built-in model");
  fmt::print("dimensions:  state {}, control {}, dt {}\n", id.state_dim, id.control_dim, id.dt);
  fmt::print("edges:       {} ({} trajectory steps)\n", n, columns.trajectory.size() / id.state_dim);
  if (n > 0) {
    fmt::print("duration:    {}..{} steps ({:.2f}..{:.2f} s)\n", *shortest, *longest, *shortest * id.dt,
               *longest * id.dt);
  }
  fmt::print("file size:   {:.1f} bytes/edge\n", static_cast<double>(file.file_bytes) / std::max<std::size_t>(n, 1));
  const bool intact = file.checksumMatches();
  if (builtin && intact && n > 0) {
    const EdgeBundle bundle(*builtin, std::move(file.columns), path);
    fmt::print("memory:      {} bytes loaded, {:.1f} bytes/edge (with indexes)\n", bundle.memoryBytes(),
               static_cast<double>(bundle.memoryBytes()) / n);
  }
  fmt::print("checksum:    {} (stored {:016x}, computed {:016x})\n", intact ? "ok" : "MISMATCH", file.stored_checksum,
             file.computed_checksum);
  if (!intact) throw InputError(path, "checksum", "does not match the contents: the file is corrupted");
  return 0;
}

int runShow(const std::string& path, const std::string& svg_path) {
  const BundleFileContents file = readBundleFile(path);
  const BundleColumns& columns = file.columns;
  const auto dim = static_cast<std::size_t>(file.identity.state_dim);

  Aabb bounds{0.0, 0.0, 0.0, 0.0};
  for (std::size_t f = 0; f < columns.trajectory.size(); f += dim) {
    bounds.min_x = std::min<double>(bounds.min_x, columns.trajectory[f]);
    bounds.max_x = std::max<double>(bounds.max_x, columns.trajectory[f]);
    bounds.min_y = std::min<double>(bounds.min_y, columns.trajectory[f + 1]);
    bounds.max_y = std::max<double>(bounds.max_y, columns.trajectory[f + 1]);
  }
  const double margin = 0.05 * std::max({bounds.max_x - bounds.min_x, bounds.max_y - bounds.min_y, 1.0});
  bounds = {bounds.min_x - margin, bounds.min_y - margin, bounds.max_x + margin, bounds.max_y + margin};

  // As paper Fig. 4: the (x, y) projection of every edge from the origin.
  SvgDrawing drawing(bounds, 400.0 / std::max(bounds.max_x - bounds.min_x, bounds.max_y - bounds.min_y));
  std::vector<Point2> polyline;
  std::size_t f = 0;
  for (std::uint32_t steps : columns.steps) {
    polyline.assign(1, Point2{0.0, 0.0});
    for (std::uint32_t k = 0; k < steps; ++k, f += dim) polyline.push_back({columns.trajectory[f], columns.trajectory[f + 1]});
    drawing.addPolyline(polyline, "steelblue", 0.002);
  }
  drawing.addPoint({0.0, 0.0}, "black", 0.01);
  drawing.save(svg_path);
  fmt::print("{}: {} edges of {}\n", svg_path, columns.edge_count, file.identity.system_name);
  return 0;
}

}  // namespace

void addBundleCommands(CLI::App& app, CliContext& ctx) {
  CLI::App* bundle = app.add_subcommand("bundle", "Generate, inspect and draw bundles of edges");
  bundle->require_subcommand(1);

  auto generate = std::make_shared<GenerateArguments>();
  CLI::App* gen = bundle->add_subcommand("generate", "Generate a bundle (parallel; identical for a seed at any --threads)");
  gen->add_option("--system", generate->system, "System name (see `bboe list`)")->required();
  gen->add_option("--model", generate->model, "Model YAML overriding the system's default parameters");
  CLI::Option* edges = gen->add_option("--edges", generate->edges, "Number of edges (default 10000, or one per grid combination)")
                           ->check(wholeNumberAtLeast(1));
  gen->add_option("--seed", generate->seed, "Random seed")->check(wholeNumberAtLeast(0));
  gen->add_option("--control-grid", generate->control_grid,
                  "A maneuver library instead of sampled controls: NAME=V1,V2,... per control, in order "
                  "(repeat the option); edge i applies combination i mod their count")
      ->take_all();
  gen->add_option("--duration-steps", generate->duration_steps,
                  "Edge durations in whole steps MIN MAX (default: the model's edge_duration_steps)")
      ->expected(2);
  gen->add_option("-o,--out", generate->out, "Bundle file to write")->required();
  gen->callback(guarded(ctx, [generate, edges, &ctx] {
    generate->edges_given = edges->count() > 0;
    return runGenerate(*generate, ctx);
  }));

  auto info_path = std::make_shared<std::string>();
  CLI::App* info = bundle->add_subcommand("info", "Counts, durations, memory and checksum verdict of a bundle file");
  info->add_option("file", *info_path, "Bundle file")->required();
  info->callback(guarded(ctx, [info_path, &ctx] { return runInfo(*info_path, ctx); }));

  auto show_path = std::make_shared<std::string>();
  auto svg_path = std::make_shared<std::string>();
  CLI::App* show = bundle->add_subcommand("show", "Draw every edge of a bundle from the origin (paper Fig. 4)");
  show->add_option("file", *show_path, "Bundle file")->required();
  show->add_option("--svg", *svg_path, "SVG file to write")->required();
  show->callback(guarded(ctx, [show_path, svg_path] { return runShow(*show_path, *svg_path); }));
}

}  // namespace bboe
