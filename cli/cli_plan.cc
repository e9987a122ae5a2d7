#include <fmt/core.h>

#include <map>

#include "cli/cli_context.h"
#include "bboe/bboe.h"
#include "cli/planner_arguments.h"
#include "framework/core/input_error.h"
#include "framework/drawing/scenario_drawing.h"
#include "framework/scenario/scenario.h"

namespace bboe {
namespace {

struct PlanArguments {
  std::string scenario;
  std::string planner = "bboe";
  std::vector<std::string> params;
  std::string bundle;
  std::uint64_t seed = 1;
  double time_limit_s = 10.0;
  std::uint64_t max_iterations = std::numeric_limits<std::uint64_t>::max();
  std::string out;
  std::string svg;
};

void drawTree(SvgDrawing& drawing, const TreeSketch& tree, const std::string& colour) {
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    if (tree.parents[i] < 0) continue;
    const Point2 segment[2] = {tree.nodes[tree.parents[i]], tree.nodes[i]};
    drawing.addPolyline(segment, colour, 0.02);
  }
}

void drawPath(SvgDrawing& drawing, const Scenario& scenario, const Solution& solution) {
  std::vector<Point2> points{{solution.start[0], solution.start[1]}};
  State x = solution.start;
  for (const Segment& segment : solution.segments) {
    const int steps = static_cast<int>(std::lround(segment.duration / solution.dt));
    for (int s = 0; s < steps; ++s) {
      x = scenario.system->step(x, segment.control);
      points.push_back({x[0], x[1]});
    }
    x = segment.end;
  }
  drawing.addPolyline(points, "#d62728", 0.06);
}

int runPlan(const PlanArguments& args, const CliContext& ctx) {
  const Scenario scenario = loadScenario(args.scenario, *ctx.systems);
  PlanRequest request{.planner = args.planner, .params = paramAssignments(args.params), .seed = args.seed,
                      .time_limit_s = args.time_limit_s, .max_iterations = args.max_iterations,
                      .sketch_trees = !args.svg.empty()};
  std::optional<EdgeBundle> bundle;
  if (!args.bundle.empty()) {
    request.bundle = &bundle.emplace(loadBundle(args.bundle, *scenario.system));
    request.bundle_label = args.bundle;
  }
  const PlanOutcome outcome = plan(scenario, request);
  const PlanResult& result = outcome.result;
  const Solution& solution = result.solution;
  const bool valid = solution.solved && outcome.validation.valid;
  const std::string& verdict = outcome.validation.verdict;
  if (!args.out.empty()) saveSolution(solution, args.out);
  if (!args.svg.empty()) {
    SvgDrawing drawing = drawScenario(scenario);
    drawTree(drawing, result.reverse_tree, "#9ecae1");
    drawTree(drawing, result.forward_tree, "#a1d99b");
    if (solution.solved) drawPath(drawing, scenario, solution);
    drawing.save(args.svg);
  }
  const PlannerStatistics& st = result.statistics;
  fmt::print("{} on {} (seed {}): {} in {:.4f} s, cost {:.3f}, {} iterations, {} propagations, trees {}/{}, setup {:.4f} s; {}\n",
             args.planner, scenario.name, args.seed, solution.solved ? "solved" : "unsolved", solution.time_s,
             solution.cost, st.iterations, st.propagation_attempts, st.forward_tree_size, st.reverse_tree_size, solution.setup_time_s, verdict);
  return solution.solved && valid ? 0 : 1;
}

}  // namespace

void addPlanCommand(CLI::App& app, CliContext& ctx) {
  auto args = std::make_shared<PlanArguments>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one scenario with a registered planner; writes a validated solution");
  cmd->add_option("scenario", args->scenario, "Scenario YAML")->required();
  cmd->add_option("--planner", args->planner, "Planner name (see `bboe list`)");
  cmd->add_option("--param", args->params, "Planner parameter key=value (repeatable)");
  cmd->add_option("--bundle", args->bundle, "Bundle file (default: the system's cached default bundle)");
  cmd->add_option("--seed", args->seed, "Random seed")->check(wholeNumberAtLeast(0));
  cmd->add_option("--time-limit", args->time_limit_s, "Time budget in seconds")->check(finitePositive());
  cmd->add_option("--max-iterations", args->max_iterations, "Iteration budget");
  cmd->add_option("--out", args->out, "Solution JSON to write");
  cmd->add_option("--svg", args->svg, "Picture of the world, both trees and the path");
  cmd->callback(guarded(ctx, [args, &ctx] { return runPlan(*args, ctx); }));
}

}  // namespace bboe
