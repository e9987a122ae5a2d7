#include "strategies/monte_carlo_extender.h"

#include <limits>

#include "framework/world/state_validity_checker.h"
#include "strategies/checked_motion.h"

namespace bboe {
namespace {

class MonteCarloExtender final : public Extender {
 public:
  MonteCarloExtender(const MonteCarloOptions& options, const Scenario& scenario)
      : options_(options), system_(*scenario.system), checker_(system_, scenario.world) {}

  std::optional<Expansion> extend(const State& node, int, const State& target, TreeDirection direction, ExtendRole,
                                  Rng& rng, PlannerStatistics& stats) override {
    std::optional<Expansion> best;
    double best_distance = std::numeric_limits<double>::infinity();
    const double h = direction == TreeDirection::kForward ? system_.dt() : -system_.dt();
    for (int k = 0; k < options_.propagations; ++k) {
      // Drawing a control costs a few random numbers: untimed, like the tree bookkeeping.
      Control u(system_.controlDim());
      if (system_.actionGrid().empty()) {
        for (int i = 0; i < u.size(); ++i) u[i] = rng.uniform(system_.controlBounds().lower[i], system_.controlBounds().upper[i]);
      } else {
        u = actionOf(system_.actionGrid(), rng.uniformIndex(actionCount(system_.actionGrid())));
      }
      const int steps = system_.minEdgeSteps() + static_cast<int>(rng.uniformIndex(system_.maxEdgeSteps() - system_.minEdgeSteps() + 1));
      std::optional<Expansion> motion = integrateChecked(checker_, ws_, node, u, steps, h, stats);
      if (!motion) continue;
      const double d = system_.distance(motion->new_state, target);
      if (d < best_distance) {
        best_distance = d;
        best = std::move(motion);
      }
    }
    return best;
  }

 private:
  MonteCarloOptions options_;
  const System& system_;
  StateValidityChecker checker_;
  ValidityWorkspace ws_;
};

class MonteCarloExtenderFactory final : public ExtenderFactory {
 public:
  void declareParams(ParamSet& params) override {
    params.declare("propagations", &options_.propagations, 1, 100000,
                   "K: random controls and durations tried per expansion; the valid one ending closest is kept");
  }
  std::unique_ptr<Extender> make(const PlanningProblem& problem) const override {
    return std::make_unique<MonteCarloExtender>(options_, *problem.scenario);
  }

 private:
  MonteCarloOptions options_;
};

}  // namespace

std::unique_ptr<ExtenderFactory> makeMonteCarloExtenderFactory() { return std::make_unique<MonteCarloExtenderFactory>(); }

}  // namespace bboe
