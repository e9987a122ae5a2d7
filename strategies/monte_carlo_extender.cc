#include "strategies/monte_carlo_extender.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "framework/bundle/bundle_query.h"
#include "framework/bundle/default_bundle.h"
#include "framework/world/state_validity_checker.h"
#include "strategies/checked_motion.h"

namespace bboe {
namespace {

// Where the K (control, steps) pairs come from: sampled within bounds or from the action set,
// or taken from random near edges of a bundle (with replacement, or each node's untried ones).
class ControlDraw {
 public:
  ControlDraw(const System& system, const EdgeBundle* bundle, const MonteCarloOptions& options)
      : system_(system),
        query_(bundle ? std::optional<BundleQuery>(std::in_place, *bundle, system) : std::nullopt),
        theta_(options.theta),
        untried_cap_(static_cast<std::size_t>(options.untried_edges)) {}

  // Called once per expansion, before the draws: the bundle's near edges of the node (index
  // `node_index` in the tree of `direction`).
  void beginExpansion(const State& node, int node_index, TreeDirection direction) {
    untried_ = nullptr;
    if (!query_) return;
    const EdgeDirection edge_direction = direction == TreeDirection::kForward ? EdgeDirection::kForward : EdgeDirection::kBackward;
    if (untried_cap_ > 0 && node_index >= 0) {
      auto& lists = untried_by_node_[direction == TreeDirection::kForward ? 0 : 1];
      if (lists.size() <= static_cast<std::size_t>(node_index)) lists.resize(static_cast<std::size_t>(node_index) + 1);
      UntriedEdges& entry = lists[static_cast<std::size_t>(node_index)];
      if (!entry.listed) {
        nearEdges(node, edge_direction);
        entry.edges.assign(ws_.near.begin(), ws_.near.begin() + static_cast<std::ptrdiff_t>(std::min(untried_cap_, ws_.near.size())));
        entry.listed = true;
      }
      untried_ = &entry.edges;
      return;
    }
    if (query_->bundle().nonPoseDim() != 0) nearEdges(node, edge_direction);
  }
  // False when no edge is left to draw from the node.
  bool draw(Rng& rng, Control& u, int& steps) {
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
    std::size_t edge = 0;
    if (untried_) {
      // Without replacement: the drawn edge leaves the node's list (order does not matter).
      if (untried_->empty()) return false;
      const std::size_t pick = rng.uniformIndex(untried_->size());
      edge = (*untried_)[pick];
      (*untried_)[pick] = untried_->back();
      untried_->pop_back();
    } else {
      const bool every_edge = bundle.nonPoseDim() == 0;
      const std::size_t candidates = every_edge ? bundle.size() : ws_.near.size();
      if (candidates == 0) return false;
      const std::size_t pick = rng.uniformIndex(candidates);
      edge = every_edge ? pick : ws_.near[pick];
    }
    u = bundle.control(edge);
    steps = bundle.steps(edge);
    return true;
  }

 private:
  struct UntriedEdges {
    bool listed = false;
    std::vector<std::uint32_t> edges;
  };
  void nearEdges(const State& node, EdgeDirection direction) { query_->nearEdges(node, theta_, direction, ws_); }

  const System& system_;
  std::optional<BundleQuery> query_;  // none: controls are sampled
  double theta_;
  std::size_t untried_cap_;
  std::vector<UntriedEdges> untried_by_node_[2];  // forward, backward tree
  std::vector<std::uint32_t>* untried_ = nullptr;  // this expansion's list, when drawing untried edges
  BundleQueryWorkspace ws_;
};

class MonteCarloExtender final : public Extender {
 public:
  MonteCarloExtender(const MonteCarloOptions& options, const Scenario& scenario, const EdgeBundle* bundle)
      : options_(options),
        system_(*scenario.system),
        checker_(system_, scenario.world),
        draw_(system_, bundle, options) {}

  std::optional<Expansion> extend(const State& node, int node_index, const State& target, TreeDirection direction,
                                  ExtendRole role, Rng& rng, PlannerStatistics& stats) override {
    std::optional<Expansion> best;
    double best_distance = std::numeric_limits<double>::infinity();
    const double h = direction == TreeDirection::kForward ? system_.dt() : -system_.dt();
    draw_.beginExpansion(node, node_index, direction);
    Control u(system_.controlDim());
    int steps = 0;
    const int propagations =
        role == ExtendRole::kRandom && options_.random_propagations > 0 ? options_.random_propagations : options_.propagations;
    for (int k = 0; k < propagations; ++k) {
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
      params.declare("untried_edges", &options_.untried_edges, 0, 100000000,
                     "n > 0: each node keeps its first n near edges and draws only those it has not tried (the official -EB "
                     "planners: 3000); 0: draws with replacement");
    }
  }
  void declareBidirectionalParams(ParamSet& params) override {
    params.declare("random_propagations", &options_.random_propagations, 0, 100000,
                   "K of the random step (Alg. 1 line 28; the official GBRRT: 1); 0: propagations");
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
