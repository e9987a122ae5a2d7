#pragma once
// One tree expansion: a motion of constant control that a tree grows by.

#include <optional>

#include "framework/core/types.h"

namespace bboe {

// Forward trees grow by motions that start at an existing node; backward (reverse) trees by
// motions that end at one, so that a reverse tree's cost-to-go is that of real motions.
enum class TreeDirection { kForward, kBackward };

struct Expansion {
  State new_state;   // the node to add: the motion's end (forward) or its start (backward)
  Control control;
  int steps = 0;     // duration in whole integration steps
  double length = 0.0;  // (x, y) distance travelled, the tree's edge cost
};

}  // namespace bboe
