#pragma once
// Placing a bundle edge at a tree state: the edge's local frame (start pose at the origin) is
// moved onto a pose. Exact placements use the stored double states; trajectories are float
// and serve collision checks only.

#include <cstddef>

#include "framework/bundle/edge_bundle.h"
#include "framework/core/types.h"
#include "systems/system.h"

namespace bboe {

// Forward: the edge starts at x's pose. The placed end keeps the edge's own non-pose values.
State placedEnd(const System& system, const EdgeBundle& bundle, std::size_t edge, const State& x);

// Backward: the pose at which the edge must start so that it ends at g's pose, i.e. g's pose
// composed with the inverse of the edge's end pose.
Pose backwardStartPose(const System& system, const EdgeBundle& bundle, std::size_t edge, const State& g);
// The edge's start state placed at backwardStartPose.
State placedStartBackward(const System& system, const EdgeBundle& bundle, std::size_t edge, const State& g);

// Trajectory state `step` (0-based, the state after step + 1 integration steps) placed at
// `pose`, from the float trajectory. Non-pose components are clamped into the state bounds
// first: float rounding must not push a value sitting on a bound (a saturated velocity, an
// angle of pi) outside it; the exact double motion was checked against the bounds when the
// edge was made.
State placedTrajectoryState(const System& system, const EdgeBundle& bundle, std::size_t edge, int step,
                            const Pose& pose);

}  // namespace bboe
