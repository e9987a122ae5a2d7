#include "strategies/bundle_extender.h"

#include "framework/bundle/bundle_query.h"
#include "framework/bundle/default_bundle.h"
#include "framework/bundle/edge_propagator.h"
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

// beta_near of one expansion over a BundleQueryWorkspace: ranked when the role's strategy
// ranks, plain near edges otherwise. TryEdge is the caller's callable, held by reference: no
// allocation per expansion.
template <class TryEdge>
class BundleCandidates final : public EdgeCandidates {
 public:
  BundleCandidates(BundleQueryWorkspace& ws, bool ranked, double& selection_time, TryEdge& try_edge)
      : ws_(ws), ranked_(ranked), selection_time_(selection_time), try_edge_(try_edge) {}

  int size() const override { return static_cast<int>(ranked_ ? ws_.ranked.size() : ws_.near.size()); }
  Candidate ranked(int k) override {
    PhaseTimer t(selection_time_);  // ranking beyond rank 0 sorts: part of selection
    const RankedCandidate c = ws_.ranked.rank(k);
    return {c.edge, c.squared_distance};
  }
  Candidate at(int i) const override {
    if (!ranked_) return {ws_.near[i], 0.0};
    const RankedCandidate c = ws_.ranked.at(i);
    return {c.edge, c.squared_distance};
  }
  std::optional<Expansion> tryEdge(std::uint32_t edge) override { return try_edge_(edge); }

 private:
  BundleQueryWorkspace& ws_;
  bool ranked_;
  double& selection_time_;
  TryEdge& try_edge_;
};

class BundleExtender final : public Extender {
 public:
  BundleExtender(const BundleExtenderOptions& options, const BundleRoles& roles, const EdgeBundle& bundle,
                 const Scenario& scenario)
      : options_(options),
        system_(*scenario.system),
        bundle_(bundle),
        query_(bundle, system_),
        propagator_(system_, bundle, scenario.world) {
    const SelectionOptions selection{.skip_n = options.skip_n, .best_of_k = options.best_of_k};
    explore_ = makeEdgeSelection(roles.explore, selection);
    exploit_ = makeEdgeSelection(roles.exploit, selection);
    exploit_alternative_ = makeEdgeSelection(roles.exploit_alternative, selection);
    random_ = makeEdgeSelection(roles.random, selection);
    random_ranks_ = roles.random != "random_single";
  }

  std::optional<Expansion> extend(const State& node, const State& target, TreeDirection direction, ExtendRole role,
                                  Rng& rng, PlannerStatistics& stats) override {
    const EdgeSelection* selection = explore_.get();
    bool ranks = true;
    if (role == ExtendRole::kExploit) {
      selection = drawBiased(options_.k_bias, rng) ? exploit_.get() : exploit_alternative_.get();
    } else if (role == ExtendRole::kRandom) {
      selection = random_.get();
      ranks = random_ranks_;  // Alg. 3 needs no ranking: skip the distance pass
    }
    const EdgeDirection edge_direction = direction == TreeDirection::kForward ? EdgeDirection::kForward : EdgeDirection::kBackward;
    {
      PhaseTimer t(stats.phases.selection_s);
      if (ranks) query_.rankNearEdges(node, target, options_.theta, edge_direction, ws_);
      else query_.nearEdges(node, options_.theta, edge_direction, ws_);
    }
    auto try_edge = [&](std::uint32_t edge) { return tryEdge(edge, node, direction, stats); };
    BundleCandidates candidates(ws_, ranks, stats.phases.selection_s, try_edge);
    return selection->select(candidates, rng);
  }

 private:
  std::optional<Expansion> tryEdge(std::uint32_t edge, const State& node, TreeDirection direction, PlannerStatistics& stats) {
    ++stats.propagation_attempts;
    EdgeMotion motion;
    {
      PhaseTimer t(stats.phases.collision_s);
      motion = direction == TreeDirection::kForward ? propagator_.extend(edge, node, validity_ws_)
                                                    : propagator_.extendBackward(edge, node, validity_ws_);
    }
    stats.collision_checks += motion.valid_steps + 1;
    if (!motion.success()) return std::nullopt;
    PhaseTimer t(stats.phases.propagation_s);
    // The edge cost is the (x, y) length of the motion integrated in double from its exact
    // start, the same sum `bboe validate` recomputes.
    const Control u = bundle_.control(edge);
    State x = direction == TreeDirection::kForward ? node : motion.state;
    double length = 0.0;
    for (int s = 0; s < motion.steps; ++s) {
      const State next = system_.step(x, u);
      length += System::positionDistance(x, next);
      x = next;
    }
    return Expansion{motion.state, u, motion.steps, length};
  }

  BundleExtenderOptions options_;
  const System& system_;
  const EdgeBundle& bundle_;
  BundleQuery query_;
  EdgePropagator propagator_;
  BundleQueryWorkspace ws_;
  ValidityWorkspace validity_ws_;
  std::unique_ptr<EdgeSelection> explore_, exploit_, exploit_alternative_, random_;
  bool random_ranks_ = false;
};

class BundleExtenderFactory final : public ExtenderFactory {
 public:
  explicit BundleExtenderFactory(BundleRoles roles) : roles_(std::move(roles)) {}

  void declareParams(ParamSet& params) override {
    params.declare("k_bias", &options_.k_bias, 0.0, 1.0, "probability of beta_biased over beta_random when exploiting");
    params.declare("N", &options_.skip_n, 1, 1000000, "the skip of beta_biased: ranks 0, N, 2N, ...; M = |near| / N");
    params.declare("theta", &options_.theta, 0.0, 1e6, "beta_near radius over the non-pose state components");
    params.declare("K", &options_.best_of_k, 1, 1000000, "edges evaluated by best_of_k");
  }

  std::unique_ptr<Extender> make(const PlanningProblem& problem) const override {
    const EdgeBundle& bundle = problem.bundle ? *problem.bundle : defaultBundle(*problem.scenario->system);
    return std::make_unique<BundleExtender>(options_, roles_, bundle, *problem.scenario);
  }

 private:
  BundleRoles roles_;
  BundleExtenderOptions options_;
};

}  // namespace

std::unique_ptr<ExtenderFactory> makeBundleExtenderFactory(BundleRoles roles) {
  return std::make_unique<BundleExtenderFactory>(std::move(roles));
}

}  // namespace bboe
