#include "strategies/search/tree_search.h"

#include "framework/core/input_error.h"

namespace bboe {

TreeSearch::TreeSearch(std::string name, std::unique_ptr<ExtenderFactory> extender)
    : name_(std::move(name)), extender_(std::move(extender)) {
  extender_->declareParams(params_);
}

PlanResult TreeSearch::solve(const PlanningProblem& problem, const Termination& termination) {
  const Scenario& scenario = *problem.scenario;
  PlanResult result;
  Solution& s = result.solution;
  s.scenario = scenario.name;
  s.system = scenario.system->name();
  s.planner_name = name_;
  s.planner_params = params_.values();
  s.planner_params["bundle"] = problem.bundle_label;
  s.seed = problem.seed;
  s.dt = scenario.system->dt();
  s.start = scenario.start;

  std::unique_ptr<Extender> extender = extender_->make(problem);
  extender->setDeadline(termination.deadline());
  Run run{scenario, *scenario.system, *extender, Rng(problem.seed), termination, result.statistics, result, problem.sketch_trees};
  search(run);  // it stops the clock (endSearch)
  s.statistics = result.statistics.toJson();
  return result;
}

void TreeSearch::finish(Run& run, const SearchTree& forward, int goal_node) const {
  finishWith(run, forward.pathTo(goal_node, run.system.dt()), forward.node(goal_node).cost);
}

void TreeSearch::endSearch(Run& run, const SearchTree& forward, const SearchTree* reverse) {
  run.stats.forward_tree_size = forward.size();
  if (reverse) run.stats.reverse_tree_size = reverse->size();
  run.result.solution.time_s = run.termination.elapsedSeconds();
  if (!run.sketch_trees) return;
  run.result.forward_tree = forward.sketch();
  if (reverse) run.result.reverse_tree = reverse->sketch();
}

void TreeSearch::finishWith(Run& run, std::vector<Segment> segments, double cost) {
  Solution& s = run.result.solution;
  s.solved = true;
  s.segments = std::move(segments);
  s.cost = cost;
  run.stats.time_to_first_solution_s = run.termination.elapsedSeconds();
  run.stats.first_solution_cost = s.cost;
}

NamedRegistry<DirectionalityEntry>& directionalityRegistry() {
  static NamedRegistry<DirectionalityEntry> registry = [] {
    NamedRegistry<DirectionalityEntry> r("tree directionality");
    r.add(unidirectionalEntry());
    r.add(bidirectionalEntry());
    r.add(connectEntry());
    return r;
  }();
  return registry;
}

const DirectionalityEntry& directionality(const std::string& name) { return directionalityRegistry().require(name, "directionality"); }

}  // namespace bboe
