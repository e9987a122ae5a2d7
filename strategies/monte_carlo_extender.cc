#include "strategies/monte_carlo_extender.h"

#include <limits>
#include <optional>

#include "framework/bundle/bundle_query.h"
#include "framework/bundle/default_bundle.h"
#include "framework/world/state_validity_checker.h"
#include "strategies/checked_motion.h"

namespace bboe {
namespace {

// Where the K (control, steps) pairs come from: sampled within bounds or from the action set,
// or taken from random near edges of a bundle.
class ControlDraw {
 public:
  ControlDraw(const System& system, const EdgeBundle* bundle, double theta)
      : system_(system), query_(bundle ? std::optional<BundleQuery>(std::in_place, *bundle, system) : std::nullopt), theta_(theta) {}

  // Called once per expansion, before the draws: the bundle's near edges of the node.
  void beginExpansion(const State& node, TreeDirection direction) {
    if (!query_ || query_->bundle().nonPoseDim() == 0) return;
    query_->nearEdges(node, theta_, direction == TreeDirection::kForward ? EdgeDirection::kForward : EdgeDirection::kBackward, ws_);
  }
  // False when the bundle has no edge near the node.
  bool draw(Rng& rng, Control& u, int& steps) const {
    if (!query_) {
      if (system_.actionGrid().empty()) {
        for (int i = 0; i < u.size(); ++i) u[i] = rng.uniform(system_.controlBounds().lower[i], system_.controlBounds().upper[i]);
      } else {
        u = actionOf(system_.actionGrid(), rng.uniformIndex(actionCount(system_.actionGrid())));
      }
      steps = system_.minEdgeSteps() + static_cast<int>(rng.uniformIndex(system_.maxEdgeSteps() - system_.minEdgeSteps() + 1));
      return true;
    }
    const EdgeBundle& bundle = query_->bundle();
    const bool every_edge = bundle.nonPoseDim() == 0;
    const std::size_t candidates = every_edge ? bundle.size() : ws_.near.size();
    if (candidates == 0) return false;
    const std::size_t pick = rng.uniformIndex(candidates);
    const std::size_t edge = every_edge ? pick : ws_.near[pick];
    u = bundle.control(edge);
    steps = bundle.steps(edge);
    return true;
  }

 private:
  const System& system_;
  std::optional<BundleQuery> query_;  // none: controls are sampled
  double theta_;
  BundleQueryWorkspace ws_;
};

class MonteCarloExtender final : public Extender {
 public:
  MonteCarloExtender(const MonteCarloOptions& options, const Scenario& scenario, const EdgeBundle* bundle)
      : options_(options),
        system_(*scenario.system),
        checker_(system_, scenario.world),
        draw_(system_, bundle, options.theta) {}

  std::optional<Expansion> extend(const State& node, int, const State& target, TreeDirection direction, ExtendRole,
                                  Rng& rng, PlannerStatistics& stats) override {
    std::optional<Expansion> best;
    double best_distance = std::numeric_limits<double>::infinity();
    const double h = direction == TreeDirection::kForward ? system_.dt() : -system_.dt();
    draw_.beginExpansion(node, direction);
    Control u(system_.controlDim());
    int steps = 0;
    for (int k = 0; k < options_.propagations; ++k) {
      // Drawing a control costs a few random numbers: untimed, like the tree bookkeeping.
      if (!draw_.draw(rng, u, steps)) break;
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
  ControlDraw draw_;
  ValidityWorkspace ws_;
};

class MonteCarloExtenderFactory final : public ExtenderFactory {
 public:
  explicit MonteCarloExtenderFactory(ControlSource source) : source_(source) {}

  void declareParams(ParamSet& params) override {
    if (source_ == ControlSource::kSampled) {
      params.declare("propagations", &options_.propagations, 1, 100000,
                     "K: random controls and durations tried per expansion; the valid one ending closest is kept");
    } else {
      params.declare("propagations", &options_.propagations, 1, 100000,
                     "K: random near bundle edges whose (control, duration) is integrated from the node; the valid one ending closest is kept");
      params.declare("theta", &options_.theta, 0.0, 1e6, "near radius over the non-pose state components for the edges drawn");
    }
  }
  void checkParams(const System& system, const ParamSet& params) const override { refuseThetaWithoutNonPose(system, params); }
  std::unique_ptr<Extender> make(const PlanningProblem& problem) const override {
    const EdgeBundle* bundle = nullptr;
    if (source_ == ControlSource::kBundle) bundle = problem.bundle ? problem.bundle : &defaultBundle(*problem.scenario->system);
    return std::make_unique<MonteCarloExtender>(options_, *problem.scenario, bundle);
  }

 private:
  ControlSource source_;
  MonteCarloOptions options_;
};

}  // namespace

std::unique_ptr<ExtenderFactory> makeMonteCarloExtenderFactory(ControlSource source) {
  return std::make_unique<MonteCarloExtenderFactory>(source);
}

}  // namespace bboe
