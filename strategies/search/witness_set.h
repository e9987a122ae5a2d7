#pragma once
// SST's witnesses (Li, Littlefield & Bekris 2016), shared by sst and boe_official: balls of a
// radius around the states that opened them, each keeping one node active, the cheapest.

#include <vector>

#include "framework/planning/state_kd_tree.h"
#include "strategies/search/search_tree.h"
#include "systems/system.h"

namespace bboe {

class WitnessSet {
 public:
  enum class Verdict { kNewRegion, kCheaper, kDominated };

  // The root opens the first ball.
  WitnessSet(const System& system, double radius, const State& root, int root_node)
      : system_(system), radius_(radius), index_(system), states_{root}, representative_{root_node} {
    index_.add(root);
  }

  // Where a state of cost-to-come `cost` falls: farther than the radius from every witness, in
  // a ball whose representative costs more, or dominated. `witness` receives its nearest witness.
  Verdict judge(const State& x, double cost, const SearchTree& tree, int& witness) const {
    witness = index_.nearest(x);
    if (system_.distance(states_[static_cast<std::size_t>(witness)], x) > radius_) return Verdict::kNewRegion;
    return cost < tree.node(representative_[static_cast<std::size_t>(witness)]).cost ? Verdict::kCheaper : Verdict::kDominated;
  }

  // Records `node` (at x) as judged, kNewRegion or kCheaper; returns the representative it
  // replaces, which turns inactive (-1 for a new ball).
  int admit(Verdict verdict, int witness, const State& x, int node) {
    if (verdict == Verdict::kNewRegion) {
      index_.add(x);
      states_.push_back(x);
      representative_.push_back(node);
      return -1;
    }
    int& representative = representative_[static_cast<std::size_t>(witness)];
    const int replaced = representative;
    representative = node;
    return replaced;
  }

 private:
  const System& system_;
  double radius_;
  StateKdTree index_;
  std::vector<State> states_;       // witness w sits at states_[w]
  std::vector<int> representative_;  // and keeps representative_[w] active
};

}  // namespace bboe
