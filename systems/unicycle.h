#pragma once
// The second-order unicycle (dynobench unicycle2_v0): state (x, y, yaw, v, w), control (a, alpha).

#include "systems/single_body_system.h"
#include "systems/system_registry.h"

namespace bboe {

class Unicycle final : public SingleBodySystem {
 public:
  using SingleBodySystem::SingleBodySystem;

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  double sweepDeviation(const State& x, const Control& u, double duration) const override;
  // The velocities (v, w) do not change under a pose transform.
  int nonPoseDim() const override { return 2; }
  void nonPoseCoordinates(const State& x, double* out) const override;
};

SystemEntry unicycleEntry();

}  // namespace bboe
