#pragma once
// Applying a bundle edge in a world: the planners' e.Propagate(x) (paper Alg. 2 line 13).
//
// Exact propagation integrates the edge's control in double from the tree state, stopping at
// the first invalid step. When the tree state's non-pose part equals the edge's (every
// diff_drive edge) the motion is the placed edge itself, so the stored float trajectory is
// checked instead, with every body grown by a margin that covers the float rounding; the
// placed double end becomes the tree state. The check is therefore never more permissive than
// `bboe validate`, which re-integrates in double.

#include <cstddef>

#include "framework/bundle/edge_bundle.h"
#include "framework/world/state_validity_checker.h"
#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe {

struct EdgeMotion {
  int steps = 0;        // the edge's duration
  int valid_steps = 0;  // steps taken before the first invalid one
  // Forward: the end reached. Backward: the placed start. Exact (double) and meaningful only
  // on success(), except after propagate(), where it is the last valid state.
  State state;
  bool success() const { return valid_steps == steps; }
};

// Growth of each footprint body that covers checking float-stored trajectory states instead
// of exact ones: the float rounding of positions up to `max_position_magnitude`, the rounding
// of every angle component (each turns bodies within boundingRadius()), and a slack for the
// double-precision difference between placing and re-integrating.
double floatTrajectoryMargin(const System& system, double max_position_magnitude);

class EdgePropagator {
 public:
  EdgePropagator(const System& system, const EdgeBundle& bundle, const World& world);

  // Integrates `edge`'s control from x in double, stopping at the first invalid step.
  EdgeMotion propagate(std::size_t edge, const State& x, ValidityWorkspace& ws) const;
  // The placed float trajectory checked with the inflated checker, swept from `start` (the
  // exact state the edge leaves, at `pose`); returns the valid steps.
  int checkPlaced(std::size_t edge, const State& start, const Pose& pose, ValidityWorkspace& ws) const;

  // Forward extension from a tree state: the placed check when the system has no non-pose
  // coordinates (the placed edge is the motion), exact propagation otherwise.
  EdgeMotion extend(std::size_t edge, const State& x, ValidityWorkspace& ws) const;
  // Backward extension: the edge placed to end at g, its start checked exactly and its
  // trajectory with the inflated checker. `state` is the placed start.
  EdgeMotion extendBackward(std::size_t edge, const State& g, ValidityWorkspace& ws) const;
  // Backward extension by integration: the edge's control integrated backward in time from g
  // in double, every step's sweep checked exactly, stopping at the first invalid one. `state` is the
  // start reached (the official code's reverse tree).
  EdgeMotion integrateBackward(std::size_t edge, const State& g, ValidityWorkspace& ws) const;

  double inflation() const { return inflated_.inflation(); }
  const StateValidityChecker& exactChecker() const { return exact_; }

 private:
  const System* system_;
  const EdgeBundle* bundle_;
  StateValidityChecker exact_;
  StateValidityChecker inflated_;
};

}  // namespace bboe
