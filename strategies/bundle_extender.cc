#include "strategies/bundle_extender.h"

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

#include "framework/bundle/bundle_query.h"
#include "framework/bundle/default_bundle.h"
#include "framework/bundle/edge_propagator.h"
#include "framework/bundle/rank_table.h"
#include "strategies/selection/edge_selection.h"

namespace bboe {
namespace {

// Ranks kept per rank-table cell; any further rank is computed exactly.
constexpr std::size_t kRankTableRanks = 64;

using RankTables = std::array<std::shared_ptr<const RankTable>, 2>;  // forward, backward

SelectionOptions selectionOptionsOf(const BundleExtenderOptions& o) {
  SelectionOptions selection;
  for (const auto& [name, value] : o.strategy_integers) selection.values[name] = value;
  for (const auto& [name, value] : o.strategy_reals) selection.values[name] = value;
  return selection;
}

// The rank tables that the roles' strategies read, found or built for the bundle; none when
// no strategy reads one or the bundle has non-pose components.
RankTables rankTablesFor(const BundleRoles& roles, const BundleExtenderOptions& options, const BundleQuery& query) {
  const SelectionOptions selection = selectionOptionsOf(options);
  bool wanted = false;
  for (const std::string* role : {&roles.explore, &roles.exploit, &roles.exploit_alternative, &roles.random, &roles.reverse}) {
    if (role->empty()) continue;
    wanted = wanted || makeEdgeSelection(*role, selection)->wantsRankTable();
  }
  if (!wanted || !RankTable::supports(query.bundle())) return {};
  const auto skip = static_cast<std::size_t>(rankSkip(static_cast<int>(query.bundle().size()), selection));
  return {sharedRankTable(query, EdgeDirection::kForward, skip, kRankTableRanks),
          sharedRankTable(query, EdgeDirection::kBackward, skip, kRankTableRanks)};
}

// beta_near of one expansion, ranked by the bundle query only as far as the strategy asks.
// TryEdge is the caller's callable, held by reference: no allocation per expansion.
template <class TryEdge>
class BundleCandidates final : public EdgeCandidates {
 public:
  BundleCandidates(const BundleQuery& query, BundleQueryWorkspace& ws, const RankTable* table, std::size_t role_slot,
                   PlannerStatistics& stats, TryEdge& try_edge)
      : query_(query), ws_(ws), table_(table), role_slot_(role_slot), stats_(stats), try_edge_(try_edge) {}

  int size() const override { return static_cast<int>(query_.candidateCount(ws_)); }
  Candidate ranked(int k, int stride) override {
    PhaseTimer t(stats_.phases.selection_s);
    const RankedCandidate c = query_.rank(static_cast<std::size_t>(k), ws_, static_cast<std::size_t>(stride));
    last_rank_ = k;
    return {c.edge, c.squared_distance};
  }
  Candidate at(int i) const override {
    const RankedCandidate c = query_.at(static_cast<std::size_t>(i), ws_);
    return {c.edge, c.squared_distance};
  }
  std::span<const std::uint32_t> tableRanks() override {
    // A table ranks every edge of the bundle: it does not apply once edges are excluded.
    if (table_ == nullptr || ws_.excluded != nullptr) return {};
    PhaseTimer t(stats_.phases.selection_s);
    return table_->lookup(query_.localTarget(ws_));
  }
  std::optional<Expansion> tryEdge(std::uint32_t edge) override {
    std::optional<Expansion> e = try_edge_(edge);
    if (last_rank_ == 0) {
      ++(e ? stats_.first_rank_successes : stats_.rank0_failures);
      ++stats_.rank0_tries_by_role[role_slot_];
      if (!e) ++stats_.rank0_failures_by_role[role_slot_];
    }
    last_rank_ = -1;
    return e;
  }

 private:
  const BundleQuery& query_;
  BundleQueryWorkspace& ws_;
  const RankTable* table_;
  std::size_t role_slot_;  // index into PlannerStatistics::kRank0Roles
  PlannerStatistics& stats_;
  TryEdge& try_edge_;
  int last_rank_ = -1;
};

class BundleExtender final : public Extender {
 public:
  BundleExtender(const BundleExtenderOptions& options, const BundleRoles& roles, const EdgeBundle& bundle,
                 const Scenario& scenario, RankTables tables)
      : options_(options),
        tables_(std::move(tables)),
        system_(*scenario.system),
        bundle_(bundle),
        query_(bundle, system_),
        propagator_(system_, bundle, scenario.world),
        integrate_backward_(options.reverse_propagation == "integrated") {
    const SelectionOptions selection = selectionOptionsOf(options);
    explore_ = makeEdgeSelection(roles.explore, selection);
    exploit_ = makeEdgeSelection(roles.exploit, selection);
    exploit_alternative_ = makeEdgeSelection(roles.exploit_alternative, selection);
    random_ = makeEdgeSelection(roles.random, selection);
    if (!roles.reverse.empty()) reverse_ = makeEdgeSelection(roles.reverse, selection);
  }

  std::optional<Expansion> extend(const State& node, int node_index, const State& target, TreeDirection direction,
                                  ExtendRole role, Rng& rng, PlannerStatistics& stats) override {
    const EdgeSelection* selection = explore_.get();
    if (role == ExtendRole::kExploit) {
      selection = drawBiased(options_.k_bias, rng) ? exploit_.get() : exploit_alternative_.get();
    } else if (role == ExtendRole::kRandom) {
      selection = random_.get();
    }
    if (direction == TreeDirection::kBackward && reverse_) selection = reverse_.get();
    const EdgeDirection edge_direction = direction == TreeDirection::kForward ? EdgeDirection::kForward : EdgeDirection::kBackward;
    std::vector<std::uint32_t>* tried = options_.skip_tried && node_index >= 0 ? &triedFrom(direction, node_index) : nullptr;
    {
      PhaseTimer t(stats.phases.selection_s);
      query_.beginRanking(node, target, options_.theta, edge_direction, ws_, tried, nearOf(node, node_index, direction));
    }
    tried_now_.clear();
    auto try_edge = [&](std::uint32_t edge) {
      if (tried) tried_now_.push_back(edge);
      return tryEdge(edge, node, direction, stats);
    };
    const std::size_t role_slot = direction == TreeDirection::kBackward ? 3 : role == ExtendRole::kExploit ? 1 : role == ExtendRole::kRandom ? 2 : 0;
    BundleCandidates candidates(query_, ws_, tables_[direction == TreeDirection::kForward ? 0 : 1].get(), role_slot, stats, try_edge);
    std::optional<Expansion> expansion = selection->select(candidates, rng);
    // Marked after the expansion: the ranking read the list as it was when it began.
    if (tried) {
      for (const std::uint32_t edge : tried_now_) tried->insert(std::lower_bound(tried->begin(), tried->end(), edge), edge);
    }
    return expansion;
  }

  bool expandsFully() const override { return true; }
  void extendAll(const State& node, TreeDirection direction, PlannerStatistics& stats, std::vector<Expansion>& out) override {
    out.clear();
    const EdgeDirection edge_direction = direction == TreeDirection::kForward ? EdgeDirection::kForward : EdgeDirection::kBackward;
    {
      PhaseTimer t(stats.phases.selection_s);
      query_.beginRanking(node, node, options_.theta, edge_direction, ws_);
    }
    const std::size_t count = query_.candidateCount(ws_);
    for (std::size_t i = 0; i < count; ++i) {
      if (auto e = tryEdge(query_.at(i, ws_).edge, node, direction, stats)) out.push_back(std::move(*e));
    }
  }

 private:
  std::optional<Expansion> tryEdge(std::uint32_t edge, const State& node, TreeDirection direction, PlannerStatistics& stats) {
    // The clock every kDeadlineCheck tries (a read costs far less than one propagation): past
    // the budget, the rest of a long expansion tries nothing.
    if (past_deadline_ || (++tries_ % kDeadlineCheck == 0 && (past_deadline_ = pastDeadline()))) return std::nullopt;
    ++stats.propagation_attempts;
    EdgeMotion motion;
    {
      PhaseTimer t(stats.phases.collision_s);
      if (direction == TreeDirection::kForward) motion = propagator_.extend(edge, node, validity_ws_);
      else if (integrate_backward_) motion = propagator_.integrateBackward(edge, node, validity_ws_);
      else motion = propagator_.extendBackward(edge, node, validity_ws_);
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
      length += system_.positionDistance(x, next);
      x = next;
    }
    return Expansion{motion.state, u, motion.steps, length};
  }

  // A tree node's beta_near, queried from the bundle's index on its first expansion and kept
  // (as the official code keeps edge_bundle_indices). Kept with the state it was queried for and
  // queried again for another, so a search that reuses an index never gets a stale set. Null
  // for a state outside the trees and for pose-only systems, whose beta_near is the whole bundle.
  const std::vector<std::uint32_t>* nearOf(const State& node, int node_index, TreeDirection direction) {
    if (node_index < 0 || bundle_.nonPoseDim() == 0) return nullptr;
    auto& lists = near_[direction == TreeDirection::kForward ? 0 : 1];
    if (lists.size() <= static_cast<std::size_t>(node_index)) lists.resize(static_cast<std::size_t>(node_index) + 1);
    KnownNear& known = lists[static_cast<std::size_t>(node_index)];
    if (!known.queried || known.state != node) {
      const EdgeDirection edge_direction = direction == TreeDirection::kForward ? EdgeDirection::kForward : EdgeDirection::kBackward;
      query_.nearEdges(node, options_.theta, edge_direction, ws_);
      known = {true, node, ws_.near};
    }
    return &known.near;
  }

  // The edges tried from one node (skip_tried), ascending: a short list per node, where a
  // mask over the bundle would cost |bundle| / 8 bytes per node.
  std::vector<std::uint32_t>& triedFrom(TreeDirection direction, int node) {
    auto& lists = tried_[direction == TreeDirection::kForward ? 0 : 1];
    if (lists.size() <= static_cast<std::size_t>(node)) lists.resize(static_cast<std::size_t>(node) + 1);
    return lists[static_cast<std::size_t>(node)];
  }

  static constexpr std::uint64_t kDeadlineCheck = 16;
  std::uint64_t tries_ = 0;
  bool past_deadline_ = false;
  BundleExtenderOptions options_;
  RankTables tables_;
  std::vector<std::vector<std::uint32_t>> tried_[2];
  struct KnownNear {
    bool queried = false;
    State state;
    std::vector<std::uint32_t> near;
  };
  std::vector<KnownNear> near_[2];  // per tree, per node index (nearOf)
  std::vector<std::uint32_t> tried_now_;
  const System& system_;
  const EdgeBundle& bundle_;
  BundleQuery query_;
  EdgePropagator propagator_;
  bool integrate_backward_;
  BundleQueryWorkspace ws_;
  ValidityWorkspace validity_ws_;
  std::unique_ptr<EdgeSelection> explore_, exploit_, exploit_alternative_, random_, reverse_;
};

class BundleExtenderFactory final : public ExtenderFactory {
 public:
  explicit BundleExtenderFactory(BundleRoles roles) : roles_(std::move(roles)) {}

  // Only what the roles read: k_bias where the exploit draw has two outcomes, and the
  // parameters the roles' strategies declare (N, M, K, ...); skip_tried and theta always
  // (checkParams refuses a theta set for a system without non-pose components).
  void declareParams(ParamSet& params) override {
    if (roles_.exploit != roles_.exploit_alternative) {
      params.declare("k_bias", &options_.k_bias, 0.0, 1.0, "probability of beta_biased over beta_random when exploiting");
    }
    std::vector<StrategyParam> declared;
    for (const std::string* role : {&roles_.explore, &roles_.exploit, &roles_.exploit_alternative, &roles_.random, &roles_.reverse}) {
      if (role->empty()) continue;
      for (const StrategyParam& p : edgeSelection(*role).params) {
        const auto same_name = std::find_if(declared.begin(), declared.end(), [&](const StrategyParam& d) { return d.name == p.name; });
        if (same_name != declared.end()) {
          if (!(*same_name == p)) throw std::logic_error("strategies of one planner declare parameter " + p.name + " differently");
          continue;
        }
        declared.push_back(p);
        if (p.integer) {
          int& field = options_.strategy_integers[p.name] = static_cast<int>(p.default_value);
          params.declare(p.name, &field, static_cast<int>(p.min), static_cast<int>(p.max), p.doc);
        } else {
          double& field = options_.strategy_reals[p.name] = p.default_value;
          params.declare(p.name, &field, p.min, p.max, p.doc);
        }
      }
    }
    params.declare("skip_tried", &options_.skip_tried,
                   "rank only edges not yet tried from the node (every try marked, successes too), as the authors' code does");
    params.declare("theta", &options_.theta, 0.0, 1e6, "beta_near radius over the non-pose state components");
  }
  void declareBidirectionalParams(ParamSet& params) override {
    params.declare("reverse_propagation", &options_.reverse_propagation, {"placed", "integrated"},
                   "a reverse-tree edge is placed to end at the node, or its control is integrated backward from the "
                   "node (the official code)");
  }

  void checkParams(const System& system, const ParamSet& params) const override { refuseThetaWithoutNonPose(system, params); }

  // The default bundle is loaded (or generated) once per process, its indexes with it; rank
  // tables are found or built for the bundle and kept for make().
  void prepare(const PlanningProblem& problem) const override {
    const EdgeBundle& bundle = bundleOf(problem);
    prepared_bundle_ = &bundle;
    prepared_tables_ = rankTablesFor(roles_, options_, BundleQuery(bundle, *problem.scenario->system));
  }

  std::unique_ptr<Extender> make(const PlanningProblem& problem) const override {
    const EdgeBundle& bundle = bundleOf(problem);
    if (prepared_bundle_ != &bundle) prepare(problem);  // setup was skipped: it runs inside the clock
    return std::make_unique<BundleExtender>(options_, roles_, bundle, *problem.scenario, prepared_tables_);
  }

 private:
  static const EdgeBundle& bundleOf(const PlanningProblem& problem) {
    return problem.bundle ? *problem.bundle : defaultBundle(*problem.scenario->system);
  }

  BundleRoles roles_;
  BundleExtenderOptions options_;
  mutable const EdgeBundle* prepared_bundle_ = nullptr;
  mutable RankTables prepared_tables_;
};

}  // namespace

std::unique_ptr<ExtenderFactory> makeBundleExtenderFactory(BundleRoles roles) {
  return std::make_unique<BundleExtenderFactory>(std::move(roles));
}

}  // namespace bboe
