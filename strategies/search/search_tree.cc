#include "strategies/search/search_tree.h"

#include <algorithm>

namespace bboe {

SearchTree::SearchTree(const System& system, const State& root) : index_(system) {
  TreeNode n;
  n.state = root;
  nodes_.push_back(n);
  index_.add(root);
}

int SearchTree::add(int parent, const Expansion& expansion) {
  TreeNode n;
  n.state = expansion.new_state;
  n.parent = parent;
  n.cost = nodes_[parent].cost + expansion.length;
  n.control = expansion.control;
  n.steps = expansion.steps;
  nodes_.push_back(n);
  index_.add(n.state);
  return size() - 1;
}

std::vector<Segment> SearchTree::pathTo(int i, double dt) const {
  std::vector<Segment> segments;
  for (; nodes_[i].parent >= 0; i = nodes_[i].parent) {
    segments.push_back({nodes_[i].control, nodes_[i].steps * dt, nodes_[i].state});
  }
  std::reverse(segments.begin(), segments.end());
  return segments;
}

TreeSketch SearchTree::sketch() const {
  TreeSketch s;
  for (const TreeNode& n : nodes_) {
    s.nodes.push_back({n.state[0], n.state[1]});
    s.parents.push_back(n.parent);
  }
  return s;
}

}  // namespace bboe
