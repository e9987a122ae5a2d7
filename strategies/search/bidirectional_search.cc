// GBRRT's bidirectional search with the BBoE changes (paper Alg. 1), followed line by line.
// The choices where the paper is silent or inconsistent are in docs/design-notes.md.
#include <cmath>
#include <limits>
#include <queue>
#include <string>

#include "strategies/search/goal_along_motion.h"
#include "strategies/search/heuristic_radius.h"
#include "strategies/search/state_sampler.h"
#include "strategies/search/tree_search.h"

namespace bboe {
namespace {

struct BidirectionalOptions {
  double p_exploit = 0.5;   // P(k): probability of an exploitation step (constant schedule)
  double gamma = 10.0;      // gamma of the shrinking radius r_k
  double delta_hr = 1.0;    // the largest r_k: how far reverse nodes focus the forward tree
  bool pop_once = false;    // a popped forward node never re-enters the queue (the authors' code)
  double delta_reach = 0.0; // reverse nodes this close to a forward node an exploitation added stop being targets
  // The queue's key: d(x, y) + h(y) (the authors' code), or g(x) + d(x, y) + h(y), with which a
  // forward node sitting on a reverse node keeps the head of the queue while it barely moves
  // (docs/design-notes.md, "The exploitation queue").
  std::string queue_key = "d_h";
  // Which forward node a new reverse node re-keys, and which reverse node keys a new forward
  // node: the single nearest within r_k (the authors' code), or every one within r_k.
  std::string queue_update = "nearest";
  std::string sampling = "uniform";  // declareSampling
  double goal_steps_within = 0.0;    // declareGoalStepsWithin
};

class BidirectionalSearch final : public TreeSearch {
 public:
  BidirectionalSearch(std::string name, std::unique_ptr<ExtenderFactory> extender)
      : TreeSearch(std::move(name), std::move(extender)) {
    params_.declare("p_exploit", &o_.p_exploit, 0.0, 1.0, "P(k): probability that an iteration exploits the reverse tree");
    params_.declare("gamma", &o_.gamma, 0.0, 1e6, "gamma of r_k = min(gamma (log|V_rev|/|V_rev|)^(1/(d+1)), delta_hr)");
    params_.declare("delta_hr", &o_.delta_hr, 0.0, 1e6, "delta_hr: the largest heuristic radius r_k");
    params_.declare("pop_once", &o_.pop_once, "a popped forward node never re-enters the queue, as in the authors' code");
    params_.declare("delta_reach", &o_.delta_reach, 0.0, 1e6,
                    "after an exploitation, reverse nodes within this distance of the new forward node are no longer "
                    "exploitation targets (the authors' code, 1.0 on the treaded vehicle); 0: off");
    params_.declare("queue_key", &o_.queue_key, {"d_h", "g_d_h"},
                    "exploitation queue key of a forward node x through a reverse node y: d(x,y) + h(y) (the authors' "
                    "code) or g(x) + d(x,y) + h(y)");
    params_.declare("queue_update", &o_.queue_update, {"nearest", "radius"},
                    "a new node of one tree keys the single nearest node of the other within r_k (the authors' code), "
                    "or every one within r_k");
    declareSampling(params_, &o_.sampling);
    declareGoalStepsWithin(params_, &o_.goal_steps_within);
    declareBidirectionalParams();
  }

 private:
  struct QueueItem {
    double key;
    int node;
    bool operator>(const QueueItem& o) const { return key > o.key || (key == o.key && node > o.node); }
  };

  void search(Run& run) override {
    const System& system = run.system;
    const StateSampler sample(system, run.scenario.world, o_.sampling);
    SearchTree forward(system, run.scenario.start);
    SearchTree reverse(system, run.scenario.goal.goal);
    std::priority_queue<QueueItem, std::vector<QueueItem>, std::greater<>> queue;
    // The key each forward node is queued with (infinity: not queued); a better key re-queues
    // the node and leaves the old entry stale (lazy decrease-key).
    constexpr double kNotQueued = std::numeric_limits<double>::infinity();
    std::vector<double> queued_key(1, kNotQueued);
    // The key a node had when it was last popped: it re-enters the queue only through a
    // strictly better reverse node, so exploitation never repeats the same (node, target) pair.
    std::vector<double> popped_key(1, kNotQueued);
    std::vector<int> near;
    // Reverse nodes that a forward node reached by exploitation has consumed (delta_reach).
    std::vector<char> consumed(1, 0);
    const double d = system.stateDim();

    const bool key_has_g = o_.queue_key == "g_d_h";
    const bool update_nearest = o_.queue_update == "nearest";
    // Lines 14 and 38 share one key through reverse node y: [g(x) +] d(x, y) + h(y).
    const auto keyThrough = [&](int f, int y) {
      const TreeNode& x = forward.node(f);
      return (key_has_g ? x.cost : 0.0) + system.distance(x.state, reverse.node(y).state) + reverse.node(y).cost;
    };
    // The best key over unconsumed reverse nodes within r of x; also exploitation's target.
    const auto bestThroughReverse = [&](int f, double r, int* best_node) {
      {
        PhaseTimer t(run.stats.phases.nearest_neighbour_s);
        reverse.withinRadius(forward.node(f).state, r, near);
      }
      double best = std::numeric_limits<double>::infinity();
      for (int y : near) {
        if (consumed[static_cast<std::size_t>(y)]) continue;
        const double key = keyThrough(f, y);
        if (key < best) {
          best = key;
          if (best_node) *best_node = y;
        }
      }
      return best;
    };
    const auto offer = [&](int f, double key) {
      if (key < queued_key[f] && key < popped_key[f]) {
        queue.push({key, f});
        queued_key[f] = key;
      }
    };
    const auto nearestIn = [&](const SearchTree& tree, const State& x) {
      PhaseTimer t(run.stats.phases.nearest_neighbour_s);
      return tree.nearest(x);
    };
    // queue_update=nearest: the node of `tree` nearest to x, or -1 when it lies beyond r.
    const auto nearestWithin = [&](const SearchTree& tree, const State& x, double r) {
      const int n = nearestIn(tree, x);
      return system.distance(x, tree.node(n).state) <= r ? n : -1;
    };
    // Line 38: a new forward node enters the queue through its nearest reverse node, if within
    // r, or through the best of those within r (queue_update).
    const auto enqueue = [&](int f, double r) {
      if (!update_nearest) return offer(f, bestThroughReverse(f, r, nullptr));
      if (const int y = nearestWithin(reverse, forward.node(f).state, r); y >= 0) offer(f, keyThrough(f, y));
    };

    for (std::uint64_t k = 1; !run.termination.shouldStop(k - 1); ++k) {
      run.stats.iterations = k;
      const double r_k = heuristicRadius(o_.gamma, o_.delta_hr, reverse.size(), d);

      // Reverse search (lines 7-14).
      {
        const State x_rand = sample(run.rng);
        const int x_near = nearestIn(reverse, x_rand);
        if (auto e = run.extender.extend(reverse.node(x_near).state, x_near, x_rand, TreeDirection::kBackward, ExtendRole::kExplore, run.rng, run.stats)) {
          const int x_rev = reverse.add(x_near, *e);
          consumed.push_back(0);
          // updatePriorityQueue (line 14): the nearest forward node, if within r_k, or every one
          // within r_k, re-keyed through the new reverse node (queue_update).
          if (update_nearest) {
            if (const int f = nearestWithin(forward, reverse.node(x_rev).state, r_k); f >= 0) offer(f, keyThrough(f, x_rev));
          } else {
            {
              PhaseTimer t(run.stats.phases.nearest_neighbour_s);
              forward.withinRadius(reverse.node(x_rev).state, r_k, near);
            }
            // Each forward node's key already holds its best through the older reverse nodes,
            // so only the path through the new one can improve it: O(1) per node, where
            // recomputing the best over every reverse node within r_k made the update
            // quadratic in r_k (docs/design-notes.md).
            for (int f : near) offer(f, keyThrough(f, x_rev));
          }
        }
      }

      // Forward search (lines 15-39).
      const double q = o_.p_exploit;
      const double c_rand = run.rng.uniform01();
      std::optional<Expansion> e_for;
      int parent = -1;
      bool exploited = false;
      if (c_rand < q) {
        ++run.stats.exploit_steps;
        int x_pop = -1;
        while (x_pop < 0 && !queue.empty()) {
          const QueueItem top = queue.top();
          queue.pop();
          if (top.key != queued_key[top.node]) continue;  // stale
          x_pop = top.node;
          queued_key[x_pop] = kNotQueued;
          popped_key[x_pop] = o_.pop_once ? -kNotQueued : top.key;
        }
        if (x_pop >= 0) {
          int x_best = -1;
          bestThroughReverse(x_pop, r_k, &x_best);
          if (x_best >= 0) {
            e_for = run.extender.extend(forward.node(x_pop).state, x_pop, reverse.node(x_best).state, TreeDirection::kForward, ExtendRole::kExploit, run.rng, run.stats);
            parent = x_pop;
            exploited = e_for.has_value();
            ++(e_for ? run.stats.exploit_successes : run.stats.exploit_failures);
          }
        }
        if (!e_for) {
          ++run.stats.explore_steps;
          const State x_rand = sample(run.rng);
          parent = nearestIn(forward, x_rand);
          e_for = run.extender.extend(forward.node(parent).state, parent, x_rand, TreeDirection::kForward, ExtendRole::kExplore, run.rng, run.stats);
        }
      }
      if (c_rand >= q || !e_for) {
        ++run.stats.random_steps;
        const State x_rand = sample(run.rng);
        parent = nearestIn(forward, x_rand);
        e_for = run.extender.extend(forward.node(parent).state, parent, x_rand, TreeDirection::kForward, ExtendRole::kRandom, run.rng, run.stats);
      }
      if (e_for) {
        const bool reaches_goal = reachesGoalAlong(system, run.scenario.goal, o_.goal_steps_within, forward.node(parent).state, *e_for);
        const int x_for = forward.add(parent, *e_for);
        queued_key.push_back(kNotQueued);
        popped_key.push_back(kNotQueued);
        if (reaches_goal) {
          finish(run, forward, x_for);
          break;
        }
        if (exploited && o_.delta_reach > 0.0) {
          PhaseTimer t(run.stats.phases.nearest_neighbour_s);
          reverse.withinRadius(forward.node(x_for).state, o_.delta_reach, near);
          for (int y : near) consumed[static_cast<std::size_t>(y)] = 1;
        }
        enqueue(x_for, r_k);
      }
    }
    endSearch(run, forward, &reverse);
  }

  BidirectionalOptions o_;
};

}  // namespace

DirectionalityEntry bidirectionalEntry() {
  return {"bidirectional", "GBRRT-style forward and reverse trees with exploration and exploitation phases (Alg. 1)",
          [](std::string name, std::unique_ptr<ExtenderFactory> extender) -> std::unique_ptr<Planner> {
            return std::make_unique<BidirectionalSearch>(std::move(name), std::move(extender));
          }};
}

}  // namespace bboe
