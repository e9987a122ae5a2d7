// The official BBoE benchmark's BoE (src/BoE.py, after Shome & Kavraki's bundle-of-edges
// search, ICRA 2021), first solution:
// - Select: with probability goal_select the unexpanded active node nearest the goal, else the
//   head slot (the last greedy child), else the open list's lowest f = g + h, with h the
//   (x, y) distance to the goal (a lower bound of the path length still to go, so f never
//   overestimates) and ties broken by insertion order.
// - A selected node in the goal region is the solution; otherwise every near edge is
//   propagated from it, and every valid motion becomes a child.
// - Witnesses of radius witness_radius keep one node active per ball, the cheapest: a child in a
//   new ball is active; a cheaper one replaces its ball's representative; a dominated one is
//   parked in a deferred list, reopened only when the open list runs dry.
// - The child of lowest h, when lower than its parent's, goes to the head slot (greedy descent).
// A child whose motion ends in the goal region ends the search at once (the official code
// detects it while expanding).
#include "strategies/search/best_first_search.h"

#include <queue>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "strategies/search/tree_search.h"
#include "strategies/search/witness_set.h"

namespace bboe {

namespace {

// Children judged between two clock reads when a full expansion is added to the tree.
constexpr std::size_t kChildrenPerClockRead = 64;

}  // namespace
namespace {

struct BestFirstOptions {
  double goal_select = 0.05;
  double witness_radius = 0.1;
};

class BestFirstSearch final : public TreeSearch {
 public:
  BestFirstSearch(std::string name, std::unique_ptr<ExtenderFactory> extender) : TreeSearch(std::move(name), std::move(extender)) {
    params_.declare("goal_select", &o_.goal_select, 0.0, 1.0,
                    "probability of expanding the unexpanded active node nearest the goal instead of the lowest f");
    params_.declare("witness_radius", &o_.witness_radius, 0.0, 1e6,
                    "delta_S: within a witness ball only the cheapest node stays active (the official min_spacing); 0: no witnesses");
  }

 private:
  // (f, insertion counter, node): the lowest f first, then the earliest.
  using Entry = std::tuple<double, std::uint64_t, int>;
  using MinHeap = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

  void search(Run& run) override {
    if (!run.extender.expandsFully()) throw std::logic_error(name() + ": its extender cannot expand every motion");
    const State& goal = run.scenario.goal.goal;
    const auto h = [&goal, &system = run.system](const State& x) { return system.positionDistance(x, goal); };
    SearchTree tree(run.system, run.scenario.start);
    std::vector<char> expanded{0}, active{1};
    MinHeap open, deferred;
    std::uint64_t counter = 0;
    open.emplace(h(run.scenario.start), counter++, 0);
    WitnessSet witnesses(run.system, o_.witness_radius, run.scenario.start, 0);
    int head = -1;
    std::vector<Expansion> children;
    const auto usable = [&](int i) { return !expanded[static_cast<std::size_t>(i)] && active[static_cast<std::size_t>(i)]; };

    for (std::uint64_t k = 1; !run.termination.shouldStop(k - 1); ++k) {
      run.stats.iterations = k;
      int v = -1;
      {
        PhaseTimer t(run.stats.phases.nearest_neighbour_s);
        if (run.rng.uniform01() < o_.goal_select) v = nearestToGoal(tree, usable, h);
        if (v < 0 && head >= 0 && usable(head)) v = head;
        head = -1;
        if (v < 0) v = pop(open, usable);
        if (v < 0) {  // the open list ran dry: reopen the parked nodes
          while (!deferred.empty()) {
            const int d = std::get<2>(deferred.top());
            deferred.pop();
            if (expanded[static_cast<std::size_t>(d)]) continue;
            active[static_cast<std::size_t>(d)] = 1;
            open.emplace(tree.node(d).cost + h(tree.node(d).state), counter++, d);
          }
          v = pop(open, usable);
        }
      }
      if (v < 0) break;  // nothing left to expand: unsolved
      expanded[static_cast<std::size_t>(v)] = 1;
      if (run.scenario.goal.contains(tree.node(v).state)) {
        finish(run, tree, v);
        break;
      }
      run.extender.extendAll(tree.node(v).state, TreeDirection::kForward, run.stats, children);
      int greedy = -1;
      bool solved = false;
      for (std::size_t i = 0; i < children.size(); ++i) {
        // A full expansion adds thousands of children; past the budget the rest are dropped.
        if (i % kChildrenPerClockRead == kChildrenPerClockRead - 1 && run.termination.remainingSeconds() <= 0.0) break;
        const Expansion& e = children[i];
        const int c = tree.add(v, e);
        expanded.push_back(0);
        if (run.scenario.goal.contains(e.new_state)) {
          finish(run, tree, c);
          solved = true;
          break;
        }
        const double g = tree.node(c).cost;
        bool is_active = true;
        if (o_.witness_radius > 0.0) {
          int witness = -1;
          const WitnessSet::Verdict verdict = witnesses.judge(e.new_state, g, tree, witness);
          is_active = verdict != WitnessSet::Verdict::kDominated;
          if (is_active) {
            if (const int replaced = witnesses.admit(verdict, witness, e.new_state, c); replaced >= 0) {
              active[static_cast<std::size_t>(replaced)] = 0;
            }
          }
        }
        active.push_back(is_active ? 1 : 0);
        (is_active ? open : deferred).emplace(g + h(e.new_state), counter++, c);
        if (is_active && (greedy < 0 || h(e.new_state) < h(tree.node(greedy).state))) greedy = c;
      }
      if (solved) break;
      if (greedy >= 0 && h(tree.node(greedy).state) < h(tree.node(v).state)) head = greedy;
    }
    endSearch(run, tree);
  }

  template <typename Usable, typename H>
  static int nearestToGoal(const SearchTree& tree, const Usable& usable, const H& h) {
    int best = -1;
    for (int i = 0; i < tree.size(); ++i) {
      if (usable(i) && (best < 0 || h(tree.node(i).state) < h(tree.node(best).state))) best = i;
    }
    return best;
  }

  template <typename Usable>
  static int pop(MinHeap& open, const Usable& usable) {
    while (!open.empty()) {
      const int i = std::get<2>(open.top());
      open.pop();
      if (usable(i)) return i;
    }
    return -1;
  }

  BestFirstOptions o_;
};

}  // namespace

std::unique_ptr<Planner> makeBestFirstSearch(std::string name, std::unique_ptr<ExtenderFactory> extender) {
  return std::make_unique<BestFirstSearch>(std::move(name), std::move(extender));
}

}  // namespace bboe
