// Db-RRT-C's search (Ortiz-Haro et al. 2024, Sec. IV.D.a; the official BBoE benchmark's
// db_rrt_c.py): two trees grown in turn, RRT-Connect style. Each iteration extends one tree
// toward a target (with probability goal_bias a random node of the other tree, else a random
// sample); a new node joins only farther than delta_disc from its own tree, and the trees are
// connected when it lies within delta_disc of the other tree. The official planner returns the
// path with that seam, which no path re-integrated from its controls can have. Here the seam is
// closed: an optimised steer (framework/steering) from the forward node toward the reverse one,
// then the reverse tree's controls re-integrated from wherever the steer ended, every state
// checked. Only a path that stays valid and ends in the goal counts; otherwise the search goes on.
#include <optional>
#include <string>
#include <vector>

#include "framework/steering/optimized_steer.h"
#include "framework/world/state_validity_checker.h"
#include "strategies/checked_motion.h"
#include "strategies/search/state_sampler.h"
#include "strategies/search/tree_search.h"

namespace bboe {
namespace {

struct ConnectOptions {
  double goal_bias = 0.05;   // probability that the target is a random node of the other tree
  double delta_disc = 0.5;   // the official delta_disc: connection distance and minimum spacing
  int seam_steps = 30;       // controls of the steer that closes the seam, one dt each
  std::string sampling = "uniform";
};

class ConnectSearch final : public TreeSearch {
 public:
  ConnectSearch(std::string name, std::unique_ptr<ExtenderFactory> extender) : TreeSearch(std::move(name), std::move(extender)) {
    params_.declare("goal_bias", &o_.goal_bias, 0.0, 1.0,
                    "probability that a tree extends toward a random node of the other tree (the official 0.05)");
    params_.declare("delta_disc", &o_.delta_disc, 0.0, 1e6,
                    "the trees connect when a new node is this close (System::distance) to the other tree; also the "
                    "minimum spacing within a tree (the official delta_disc)");
    params_.declare("seam_steps", &o_.seam_steps, 1, 10000, "controls of the optimised steer that closes the seam, one dt each");
    declareSampling(params_, &o_.sampling);
    declareBidirectionalParams();
  }

 private:
  struct ClosedPath {
    std::vector<Segment> segments;
    double cost = 0.0;
  };

  void search(Run& run) override {
    const System& system = run.system;
    SearchTree forward(system, run.scenario.start);
    SearchTree reverse(system, run.scenario.goal.goal);
    const StateSampler sample(system, run.scenario.world, o_.sampling);
    const StateValidityChecker checker(system, run.scenario.world);
    ValidityWorkspace ws;
    for (std::uint64_t k = 1; !run.termination.shouldStop(k - 1); ++k) {
      run.stats.iterations = k;
      const bool grow_forward = k % 2 == 1;
      SearchTree& tree = grow_forward ? forward : reverse;
      const SearchTree& other = grow_forward ? reverse : forward;
      const State target = run.rng.uniform01() < o_.goal_bias
                               ? other.node(static_cast<int>(run.rng.uniformIndex(static_cast<std::size_t>(other.size())))).state
                               : sample(run.rng);
      int parent;
      {
        PhaseTimer t(run.stats.phases.nearest_neighbour_s);
        parent = tree.nearest(target);
      }
      const std::optional<Expansion> e =
          run.extender.extend(tree.node(parent).state, parent, target,
                              grow_forward ? TreeDirection::kForward : TreeDirection::kBackward, ExtendRole::kExplore, run.rng, run.stats);
      if (!e) continue;
      int met;
      {
        PhaseTimer t(run.stats.phases.nearest_neighbour_s);
        if (system.distance(tree.node(tree.nearest(e->new_state)).state, e->new_state) <= o_.delta_disc) continue;
        met = other.nearest(e->new_state);
      }
      const int added = tree.add(parent, *e);
      if (system.distance(other.node(met).state, e->new_state) > o_.delta_disc) continue;
      ++run.stats.seam_connections;
      if (run.stats.time_to_first_connection_s < 0.0) run.stats.time_to_first_connection_s = run.termination.elapsedSeconds();
      if (auto path = closeSeam(run, checker, ws, forward, grow_forward ? added : met, reverse, grow_forward ? met : added)) {
        ++run.stats.seams_closed;
        finishWith(run, std::move(path->segments), path->cost);
        break;
      }
    }
    endSearch(run, forward, &reverse);
  }

  // Start -> forward node f, the steer toward reverse node r, then r's motions to the goal
  // re-integrated from where the steer ended. nullopt when a state is invalid or the end misses
  // the goal.
  std::optional<ClosedPath> closeSeam(Run& run, const StateValidityChecker& checker, ValidityWorkspace& ws,
                                      const SearchTree& forward, int f, const SearchTree& reverse, int r) const {
    const System& system = run.system;
    ClosedPath path{forward.pathTo(f, system.dt()), forward.node(f).cost};
    State x = forward.node(f).state;
    const auto apply = [&](const Control& u, int steps) {
      const std::optional<Expansion> motion = integrateChecked(checker, ws, x, u, steps, system.dt(), run.stats);
      if (!motion) return false;
      x = motion->new_state;
      path.cost += motion->length;
      path.segments.push_back({u, steps * system.dt(), x});
      return true;
    };
    OptimizedSteerOptions steer_options;
    steer_options.steps = o_.seam_steps;
    OptimizedSteer steer;
    {
      PhaseTimer t(run.stats.phases.propagation_s);
      steer = optimizeSteer(system, x, reverse.node(r).state, steer_options);
    }
    for (const Control& u : steer.controls) {
      if (!apply(u, 1)) return std::nullopt;
    }
    // A reverse node's motion runs forward in time from it to its parent.
    for (int n = r; reverse.node(n).parent >= 0; n = reverse.node(n).parent) {
      if (!apply(reverse.node(n).control, reverse.node(n).steps)) return std::nullopt;
    }
    if (!run.scenario.goal.contains(x)) return std::nullopt;
    return path;
  }

  ConnectOptions o_;
};

}  // namespace

DirectionalityEntry connectEntry() {
  return {"connect", "two trees grown in turn and connected within delta_disc, the seam closed by an optimised steer (Db-RRT-C)",
          [](std::string name, std::unique_ptr<ExtenderFactory> extender) -> std::unique_ptr<Planner> {
            return std::make_unique<ConnectSearch>(std::move(name), std::move(extender));
          }};
}

}  // namespace bboe
