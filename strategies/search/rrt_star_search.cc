// Kinodynamic RRT* (Karaman & Frazzoli 2011) without a steering function (issue 5). There is
// no two-point boundary solver, so "connect node a to state b" means: one extension from a
// toward b (K Monte-Carlo propagations for rrt_star) whose valid end lies within
// connect_tolerance of b (System::distance). Every choice below keeps each tree edge a real
// motion that starts exactly at its parent's state, so every reported path re-integrates.
//
// - Extend as rrt: from the nearest node toward a goal-biased sample; its end is x_new.
// - Choose-parent: every near node that could beat the current cost-to-come tries to connect
//   to x_new; the cheapest success becomes the parent, and the new node is that motion's exact
//   end (within the tolerance of x_new), never x_new itself.
// - Rewire: a near node X that the new node connects to more cheaply is not re-parented: X's
//   children's motions start at X's exact state, which the connection only reaches within the
//   tolerance. Instead the connection's end is added as a new node (a cheaper copy of X) and X
//   is marked superseded by it. Nodes never move and costs never change, so no subtree has to
//   be re-integrated or re-checked; X's descendants keep their cost until the tree reaches
//   them again more cheaply.
// - Superseded nodes stay in the nearest-neighbour index (it cannot remove), and every query
//   result is mapped to its live representative by following the supersede chain (each step
//   strictly lowers the cost, so it ends): the tree grows from the cheapest copy.
// - Solution-branch repair: since copies do not carry their original's subtree, a cheaper
//   copy of a node on the best goal branch does not by itself improve the solution. After each
//   rewire the branch's remaining motions (same controls and durations) are re-integrated from
//   the cheapest copy of its first superseded node (then the next, ...); when every step stays
//   valid and the end is still in the goal region, the re-integrated chain is added as new
//   nodes and becomes the solution.
// - The solution is the cheapest node inside the goal region. By default the search stops at
//   the first one, like the other planners; with continue_after_first it runs until the
//   termination and records cost_over_time at each improvement.
#include "strategies/search/rrt_star_search.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "framework/world/state_validity_checker.h"
#include "strategies/checked_motion.h"
#include "strategies/search/state_sampler.h"
#include "strategies/search/tree_search.h"

namespace bboe {
namespace {

// The search tree plus, for each node, the cheaper copy that superseded it (-1: live).
class SupersedingTree {
 public:
  SupersedingTree(const System& system, const State& root) : tree_(system, root), superseded_by_(1, -1) {}

  int add(int parent, const Expansion& motion) {
    superseded_by_.push_back(-1);
    return tree_.add(parent, motion);
  }
  void supersede(int node, int copy) { superseded_by_[node] = copy; }
  bool live(int i) const { return superseded_by_[i] < 0; }
  int representative(int i) const {
    while (superseded_by_[i] >= 0) i = superseded_by_[i];
    return i;
  }

  int nearestLive(const State& x) const { return representative(tree_.nearest(x)); }
  // The live representatives of the nodes within `radius` of x, ascending, each once.
  void nearLive(const State& x, double radius, std::vector<int>& out) const {
    tree_.withinRadius(x, radius, out);
    for (int& i : out) i = representative(i);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  const SearchTree& tree() const { return tree_; }
  const TreeNode& node(int i) const { return tree_.node(i); }
  int size() const { return tree_.size(); }

 private:
  SearchTree tree_;
  std::vector<int> superseded_by_;
};

struct RrtStarOptions {
  double goal_bias = 0.05;
  double gamma = 10.0;
  double max_near_radius = 1.0;
  double connect_tolerance = 0.2;
  bool continue_after_first = false;
  std::string sampling = "uniform";
};

class RrtStarSearch final : public TreeSearch {
 public:
  RrtStarSearch(std::string name, std::unique_ptr<ExtenderFactory> extender)
      : TreeSearch(std::move(name), std::move(extender)) {
    params_.declare("goal_bias", &o_.goal_bias, 0.0, 1.0, "probability of extending toward the goal (OMPL's default 0.05)");
    params_.declare("gamma", &o_.gamma, 0.0, 1e6,
                    "near radius gamma * (ln n / n)^(1/d), n the tree size and d the state dimension (RRT*'s shrinking "
                    "ball; 10 is about OMPL's value for a 10 x 10 m diff_drive world)");
    params_.declare("max_near_radius", &o_.max_near_radius, 0.0, 1e6,
                    "cap on the near radius (System::distance): about what one motion can reach");
    params_.declare("connect_tolerance", &o_.connect_tolerance, 1e-9, 1e6,
                    "a choose-parent or rewire propagation connects when it ends this close (System::distance) to its target");
    params_.declare("continue_after_first", &o_.continue_after_first,
                    "keep improving the solution until the termination instead of stopping at the first");
    declareSampling(params_, &o_.sampling);
  }

 private:
  class Growth;
  void search(Run& run) override;

  RrtStarOptions o_;
};

// One solve's tree, its best goal node and the first solution's figures.
class RrtStarSearch::Growth {
 public:
  Growth(Run& run, const RrtStarOptions& options)
      : run_(run),
        o_(options),
        sample_(run.system, run.scenario.world, options.sampling),
        tree_(run.system, run.scenario.start),
        checker_(run.system, run.scenario.world) {}

  // Extend, choose the parent, rewire, repair the solution branch.
  void iterate() {
    const bool toward_goal = run_.rng.uniform01() < o_.goal_bias;
    const State target = toward_goal ? run_.scenario.goal.goal : sample_(run_.rng);
    int parent;
    {
      PhaseTimer t(run_.stats.phases.nearest_neighbour_s);
      parent = tree_.nearestLive(target);
    }
    const std::optional<Expansion> motion = run_.extender.extend(
        tree_.node(parent).state, parent, target, TreeDirection::kForward, toward_goal ? ExtendRole::kExploit : ExtendRole::kExplore,
        run_.rng, run_.stats);
    if (!motion) return;
    {
      PhaseTimer t(run_.stats.phases.nearest_neighbour_s);
      tree_.nearLive(motion->new_state, nearRadius(), near_);
    }
    const int added = addWithCheapestParent(parent, *motion);
    if (rewireFrom(added) && solved()) repairSolutionBranch();
  }

  bool solved() const { return best_goal_ >= 0; }
  int bestGoal() const { return best_goal_; }
  double firstSolutionTime() const { return first_time_; }
  double firstSolutionCost() const { return first_cost_; }
  const SupersedingTree& tree() const { return tree_; }

 private:
  double nearRadius() const {
    const double n = tree_.size();
    return std::min(o_.gamma * std::pow(std::log(n) / n, 1.0 / run_.system.stateDim()), o_.max_near_radius);
  }

  // Choose-parent: the near node that connects to the motion's end most cheaply, if any beats
  // `parent`; the node added is that connection's exact end.
  int addWithCheapestParent(int parent, Expansion motion) {
    const State x_new = motion.new_state;
    double best_cost = tree_.node(parent).cost + motion.length;
    for (int n : near_) {
      if (n == parent || costLowerBound(tree_.node(n), x_new) >= best_cost) continue;
      const std::optional<Expansion> c = connect(tree_.node(n).state, x_new);
      if (c && tree_.node(n).cost + c->length < best_cost) {
        best_cost = tree_.node(n).cost + c->length;
        parent = n;
        motion = *c;
      }
    }
    const int added = tree_.add(parent, motion);
    offerGoal(added);
    return added;
  }

  // Rewire: each live near node the new node connects to more cheaply gets a cheaper copy.
  // Returns whether any did.
  bool rewireFrom(int added) {
    bool any = false;
    for (int x : near_) {
      if (x == tree_.node(added).parent || !tree_.live(x)) continue;
      const double old_cost = tree_.node(x).cost;
      if (costLowerBound(tree_.node(added), tree_.node(x).state) >= old_cost) continue;
      const std::optional<Expansion> c = connect(tree_.node(added).state, tree_.node(x).state);
      if (!c || tree_.node(added).cost + c->length >= old_cost) continue;
      const int copy = tree_.add(added, *c);
      tree_.supersede(x, copy);
      offerGoal(copy);
      any = true;
    }
    return any;
  }

  // Re-integrates the best goal branch below its first superseded node whose cheapest copy
  // carries it to the goal (see the top of the file).
  void repairSolutionBranch() {
    std::vector<int> branch;  // root first
    for (int i = best_goal_; i >= 0; i = tree_.node(i).parent) branch.push_back(i);
    std::reverse(branch.begin(), branch.end());
    for (std::size_t a = 0; a + 1 < branch.size(); ++a) {
      const int copy = tree_.representative(branch[a]);
      if (copy != branch[a] && replayBranch(copy, branch, a + 1)) return;
    }
  }

  // Adds branch[first..]'s motions replayed from node `from` when they stay valid and end in
  // the goal more cheaply; each replayed node supersedes its live original.
  bool replayBranch(int from, const std::vector<int>& branch, std::size_t first) {
    std::vector<Expansion> motions;
    State x = tree_.node(from).state;
    double cost = tree_.node(from).cost;
    for (std::size_t j = first; j < branch.size(); ++j) {
      const std::optional<Expansion> m = replay(x, tree_.node(branch[j]));
      if (!m) return false;
      x = m->new_state;
      cost += m->length;
      motions.push_back(*m);
    }
    if (!run_.scenario.goal.contains(x) || cost >= tree_.node(best_goal_).cost) return false;
    int parent = from;
    for (std::size_t k = 0; k < motions.size(); ++k) {
      const int original = branch[first + k];
      const int copy = tree_.add(parent, motions[k]);
      if (tree_.live(original) && tree_.node(copy).cost < tree_.node(original).cost) tree_.supersede(original, copy);
      parent = copy;
    }
    offerGoal(parent);
    return true;
  }

  // The node's own motion (control and duration) integrated from x instead of its parent.
  std::optional<Expansion> replay(const State& x, const TreeNode& original) {
    return integrateChecked(checker_, ws_, x, original.control, original.steps, run_.system.dt(), run_.stats);
  }

  // A connection's cost from `from` can be no lower than this: a motion is at least as long as
  // the straight line to its end, which lies within connect_tolerance / (x, y) weight of `to`.
  double costLowerBound(const TreeNode& from, const State& to) const {
    const double slack = o_.connect_tolerance / run_.system.leastPositionWeight();
    return from.cost + std::max(0.0, run_.system.positionDistance(from.state, to) - slack);
  }

  std::optional<Expansion> connect(const State& from, const State& to) {
    std::optional<Expansion> e = run_.extender.extend(from, kNotATreeNode, to, TreeDirection::kForward, ExtendRole::kExploit, run_.rng, run_.stats);
    if (e && run_.system.distance(e->new_state, to) <= o_.connect_tolerance) return e;
    return std::nullopt;
  }

  // Keeps node i as the solution when it is in the goal region and cheaper.
  void offerGoal(int i) {
    const TreeNode& n = tree_.node(i);
    if (!run_.scenario.goal.contains(n.state) || (solved() && n.cost >= tree_.node(best_goal_).cost)) return;
    if (!solved()) {
      first_time_ = run_.termination.elapsedSeconds();
      first_cost_ = n.cost;
    }
    best_goal_ = i;
    if (o_.continue_after_first) run_.stats.cost_over_time.push_back({run_.termination.elapsedSeconds(), n.cost});
  }

  Run& run_;
  const RrtStarOptions& o_;
  const StateSampler sample_;
  SupersedingTree tree_;
  StateValidityChecker checker_;
  ValidityWorkspace ws_;
  std::vector<int> near_;
  int best_goal_ = -1;
  double first_time_ = -1.0;
  double first_cost_ = -1.0;
};

void RrtStarSearch::search(Run& run) {
  Growth growth(run, o_);
  for (std::uint64_t k = 1; !run.termination.shouldStop(k - 1); ++k) {
    run.stats.iterations = k;
    growth.iterate();
    if (growth.solved() && !o_.continue_after_first) break;
  }
  if (growth.solved()) {
    finish(run, growth.tree().tree(), growth.bestGoal());
    // finish() stamps "now" as the first solution; with continue_after_first the best came later.
    run.stats.time_to_first_solution_s = growth.firstSolutionTime();
    run.stats.first_solution_cost = growth.firstSolutionCost();
  }
  endSearch(run, growth.tree().tree());
}

}  // namespace

std::unique_ptr<Planner> makeRrtStarSearch(std::string name, std::unique_ptr<ExtenderFactory> extender) {
  return std::make_unique<RrtStarSearch>(std::move(name), std::move(extender));
}

}  // namespace bboe
