#include "framework/bundle/edge_placement.h"

#include <algorithm>

namespace bboe {

State placedEnd(const System& system, const EdgeBundle& bundle, std::size_t edge, const State& x) {
  return system.transform(bundle.endState(edge), system.poseOf(x));
}

Pose backwardStartPose(const System& system, const EdgeBundle& bundle, std::size_t edge, const State& g) {
  // The origin seen from the end pose is the inverse of the end pose; placing it at g composes.
  const State origin = State::Zero(system.stateDim());
  return system.poseOf(system.transform(system.inverseTransform(origin, system.poseOf(bundle.endState(edge))),
                                         system.poseOf(g)));
}

State placedStartBackward(const System& system, const EdgeBundle& bundle, std::size_t edge, const State& g) {
  return system.transform(bundle.startState(edge), backwardStartPose(system, bundle, edge, g));
}

State placedTrajectoryState(const System& system, const EdgeBundle& bundle, std::size_t edge, int step,
                            const Pose& pose) {
  const int dim = system.stateDim();
  const float* stored = bundle.trajectory(edge).data() + static_cast<std::size_t>(step) * dim;
  State local(dim);
  for (int c = 0; c < dim; ++c) local[c] = stored[c];
  const StateBounds& bounds = system.stateBounds();
  for (int c = kPoseDim; c < dim; ++c) local[c] = std::clamp(local[c], bounds.lower[c], bounds.upper[c]);
  return system.transform(local, pose);
}

}  // namespace bboe
