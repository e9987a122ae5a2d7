#pragma once
// A search tree stored in vectors, indexed for nearest neighbours. For a forward tree a node's
// cost is the cost-to-come g; for a reverse tree it is the cost-to-go h through real motions.

#include <vector>

#include "framework/planning/planner.h"
#include "framework/planning/state_kd_tree.h"
#include "framework/solution/solution.h"
#include "strategies/expansion.h"
#include "systems/system.h"

namespace bboe {

struct TreeNode {
  State state;
  int parent = -1;
  double cost = 0.0;
  Control control;  // of the motion between parent and this node
  int steps = 0;
};

class SearchTree {
 public:
  SearchTree(const System& system, const State& root);

  // Adds the expansion's new state as a child of `parent`; returns its index.
  int add(int parent, const Expansion& expansion);
  const TreeNode& node(int i) const { return nodes_[i]; }
  int size() const { return static_cast<int>(nodes_.size()); }

  int nearest(const State& x) const { return index_.nearest(x); }
  void withinRadius(const State& x, double radius, std::vector<int>& out) const { index_.withinRadius(x, radius, out); }

  // The forward motions from the root to node i.
  std::vector<Segment> pathTo(int i, double dt) const;
  TreeSketch sketch() const;

 private:
  std::vector<TreeNode> nodes_;
  StateKdTree index_;
};

}  // namespace bboe
