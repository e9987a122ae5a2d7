#include "strategies/ompl/ompl_planner.h"

#include <atomic>
#include <cmath>
#include <map>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>

#include "strategies/ompl/ompl_problem.h"
#include "strategies/ompl/ompl_seed.h"
#include "strategies/ompl/ompl_space.h"

namespace bboe::ompl_adapter {
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

std::atomic<std::uint64_t> runs_in_process{0};

// The planner's own declared settings after setup (OMPL fills defaults such as EST's range
// there), numbers as numbers.
nlohmann::json omplSettings(const ob::Planner& planner) {
  std::map<std::string, std::string> settings;
  planner.params().getParams(settings);
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, text] : settings) {
    std::size_t used = 0;
    try {
      const double value = std::stod(text, &used);
      if (used == text.size()) {
        out[name] = value;
        continue;
      }
    } catch (const std::exception&) {
    }
    out[name] = text;
  }
  return out;
}

// Each control for its whole number of steps from our own start, so that the ends and the
// cost are exactly what the validator recomputes.
void convertPath(const oc::PathControl& path, const oc::ControlSpace& controls, const System& system, Solution& s) {
  State x = s.start;
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    const Control u = fromOmpl(controls, path.getControl(i));
    const long steps = std::lround(path.getControlDuration(i) / system.dt());
    for (long k = 0; k < steps; ++k) {
      const State next = system.step(x, u);
      s.cost += system.positionDistance(x, next);
      x = next;
    }
    s.segments.push_back({u, static_cast<double>(steps) * system.dt(), x});
  }
}

TreeSketch sketch(const ob::PlannerData& data, const ob::StateSpace& space) {
  TreeSketch tree;
  std::vector<unsigned int> parents;
  for (unsigned int v = 0; v < data.numVertices(); ++v) {
    const State x = fromOmpl(space, data.getVertex(v).getState());
    tree.nodes.push_back({x[0], x[1]});
    parents.clear();
    data.getIncomingEdges(v, parents);
    tree.parents.push_back(parents.empty() ? -1 : static_cast<int>(parents.front()));
  }
  return tree;
}

}  // namespace

PlanResult OmplPlanner::solve(const PlanningProblem& problem, const Termination& termination) {
  // Before any OMPL object exists: each one draws its RNG seed when it is constructed.
  const bool seed_took_effect = omplSeedOnce(problem.seed);
  const std::uint64_t run_in_process = runs_in_process++;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  const Scenario& scenario = *problem.scenario;
  const System& system = *scenario.system;
  PlanResult result;
  Solution& s = result.solution;
  s.scenario = scenario.name;
  s.system = system.name();
  s.planner_name = name_;
  s.seed = problem.seed;
  s.dt = system.dt();
  s.start = scenario.start;
  s.planner_params = params_.values();
  s.planner_params["ompl_seed"] = omplProcessSeed();
  s.planner_params["ompl_seed_took_effect"] = seed_took_effect;
  s.planner_params["ompl_run_in_process"] = run_in_process;

  OmplProblem ompl_problem = makeOmplProblem(scenario);
  configureProblem(*ompl_problem.pdef);
  const ob::PlannerPtr planner = makePlanner(ompl_problem.si);
  planner->setProblemDefinition(ompl_problem.pdef);
  planner->setup();
  s.planner_params["ompl_settings"] = omplSettings(*planner);

  const OmplCounters& counters = *ompl_problem.counters;
  const ob::PlannerTerminationCondition ptc(
      [&termination, &counters] { return termination.shouldStop(counters.control_samples); });
  const ob::PlannerStatus status = planner->solve(ptc);
  s.time_s = termination.elapsedSeconds();

  PlannerStatistics& stats = result.statistics;
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    convertPath(*ompl_problem.pdef->getSolutionPath()->as<oc::PathControl>(), *ompl_problem.si->getControlSpace(),
                system, s);
    s.solved = !s.segments.empty() && scenario.goal.contains(s.segments.back().end);
  }
  if (s.solved) {
    stats.time_to_first_solution_s = s.time_s;
    stats.first_solution_cost = s.cost;
  } else {
    s.segments.clear();
    s.cost = 0.0;
  }

  ob::PlannerData data(ompl_problem.si);
  planner->getPlannerData(data);
  stats.iterations = data.numVertices();
  stats.forward_tree_size = data.numVertices();
  stats.propagation_attempts = counters.control_samples;
  stats.collision_checks = counters.validity_checks;
  stats.phases = counters.phases;
  if (problem.sketch_trees) result.forward_tree = sketch(data, *ompl_problem.si->getStateSpace());
  s.statistics = stats.toJson();
  s.statistics["graph_states"] = data.numVertices();
  s.statistics["integration_steps"] = counters.integration_steps;
  s.statistics["ompl_status"] = status.asString();
  return result;
}

}  // namespace bboe::ompl_adapter
