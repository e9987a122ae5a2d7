// Stable Sparse RRT (Li, Littlefield & Bekris, IJRR 2016), as the official BBoE benchmark's
// SST runs it (src/sst.py: best-of-K propagation toward the sample, stop at the first
// solution):
// - BestNear: the active node of lowest cost-to-come within selection_radius of a goal-biased
//   sample, else the nearest active node.
// - Extend it toward the sample with the extender (K propagations, the closest valid kept).
// - A new state in the goal region ends the search. Otherwise its nearest witness decides:
//   farther than pruning_radius, the state becomes a node and a witness of its own; within it,
//   the state becomes a node only if it is cheaper than the witness's representative, which
//   it then replaces (the old one turns inactive); else it is dropped.
// Inactive nodes stay in the tree (their children's motions start at their states) but are
// never selected again. The nearest-neighbour index cannot remove, so "nearest active" widens
// a radius query around the nearest node until it meets an active one.
#include "strategies/search/sst_search.h"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "strategies/search/goal_along_motion.h"
#include "strategies/search/state_sampler.h"
#include "strategies/search/tree_search.h"
#include "strategies/search/witness_set.h"

namespace bboe {
namespace {

struct SstOptions {
  double goal_bias = 0.05;
  double selection_radius = 0.2;
  double pruning_radius = 0.1;
  std::string sampling = "uniform";
  double goal_steps_within = 0.0;
};

class SstSearch final : public TreeSearch {
 public:
  SstSearch(std::string name, std::unique_ptr<ExtenderFactory> extender) : TreeSearch(std::move(name), std::move(extender)) {
    params_.declare("goal_bias", &o_.goal_bias, 0.0, 1.0, "probability of extending toward the goal (OMPL's default 0.05)");
    params_.declare("selection_radius", &o_.selection_radius, 0.0, 1e6,
                    "delta_BN: the cheapest active node within this distance of the sample is extended (OMPL's default 0.2)");
    params_.declare("pruning_radius", &o_.pruning_radius, 0.0, 1e6,
                    "delta_s: witness radius; within it only the cheapest node stays active (OMPL's default 0.1)");
    declareSampling(params_, &o_.sampling);
    declareGoalStepsWithin(params_, &o_.goal_steps_within);
  }

 private:
  void search(Run& run) override {
    SearchTree tree(run.system, run.scenario.start);
    const StateSampler sample(run.system, run.scenario.world, o_.sampling);
    std::vector<char> active{1};
    WitnessSet witnesses(run.system, o_.pruning_radius, run.scenario.start, 0);
    std::vector<int> near;
    for (std::uint64_t k = 1; !run.termination.shouldStop(k - 1); ++k) {
      run.stats.iterations = k;
      const bool toward_goal = run.rng.uniform01() < o_.goal_bias;
      const State target = toward_goal ? run.scenario.goal.goal : sample(run.rng);
      int parent;
      {
        PhaseTimer t(run.stats.phases.nearest_neighbour_s);
        parent = bestNear(run.system, tree, active, target, near);
      }
      auto e = run.extender.extend(tree.node(parent).state, parent, target, TreeDirection::kForward,
                                         toward_goal ? ExtendRole::kExploit : ExtendRole::kExplore, run.rng, run.stats);
      if (!e) continue;
      if (reachesGoalAlong(run.system, run.scenario.goal, o_.goal_steps_within, tree.node(parent).state, *e)) {
        finish(run, tree, tree.add(parent, *e));
        break;
      }
      int witness = -1;
      const WitnessSet::Verdict verdict = witnesses.judge(e->new_state, tree.node(parent).cost + e->length, tree, witness);
      if (verdict == WitnessSet::Verdict::kDominated) continue;
      const int added = tree.add(parent, *e);
      active.push_back(1);
      if (const int replaced = witnesses.admit(verdict, witness, e->new_state, added); replaced >= 0) {
        active[static_cast<std::size_t>(replaced)] = 0;
      }
    }
    endSearch(run, tree);
  }

  int bestNear(const System& system, const SearchTree& tree, const std::vector<char>& active, const State& target,
               std::vector<int>& near) const {
    const auto is_active = [&active](int i) { return active[static_cast<std::size_t>(i)] != 0; };
    tree.withinRadius(target, o_.selection_radius, near);
    int best = -1;
    for (const int i : near) {
      if (is_active(i) && (best < 0 || tree.node(i).cost < tree.node(best).cost)) best = i;
    }
    if (best >= 0) return best;
    const int nearest = tree.nearest(target);
    if (is_active(nearest)) return nearest;
    // Widen until an active node falls in: every witness keeps one node active, so one exists.
    double radius = std::max(system.distance(tree.node(nearest).state, target), 1e-6);
    for (;;) {
      radius *= 2.0;
      tree.withinRadius(target, radius, near);
      double best_distance = std::numeric_limits<double>::infinity();
      for (const int i : near) {
        const double d = system.distance(tree.node(i).state, target);
        if (is_active(i) && d < best_distance) {
          best_distance = d;
          best = i;
        }
      }
      if (best >= 0) return best;
    }
  }

  SstOptions o_;
};

}  // namespace

std::unique_ptr<Planner> makeSstSearch(std::string name, std::unique_ptr<ExtenderFactory> extender) {
  return std::make_unique<SstSearch>(std::move(name), std::move(extender));
}

}  // namespace bboe
