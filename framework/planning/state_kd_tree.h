#pragma once
// Nearest-neighbour index over tree states with the System's metric (nanoflann).
// The metric is a weighted Euclidean distance with wrap-around on angle components; it is
// made exact by querying the shifted images (+-2 pi) of each angle component only when the
// current search radius reaches across the wrap boundary.

#include <memory>
#include <vector>

#include "framework/core/types.h"
#include "systems/system.h"

namespace bboe {

class StateKdTree {
 public:
  explicit StateKdTree(const System& system);
  ~StateKdTree();
  StateKdTree(StateKdTree&&) noexcept;
  StateKdTree& operator=(StateKdTree&&) noexcept;

  // Adds a state; its index is the number of states added before it.
  void add(const State& x);
  std::size_t size() const;

  // The index of the state nearest to x (System::distance), -1 when empty.
  int nearest(const State& x) const;
  // Indices of the states within `radius` (System::distance <= radius) of x, ascending.
  void withinRadius(const State& x, double radius, std::vector<int>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bboe
