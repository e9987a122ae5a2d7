#pragma once
// The first-order unicycle (dynobench unicycle1_v0): state (x, y, yaw), control (v, w).

#include "systems/single_body_system.h"
#include "systems/system_registry.h"

namespace bboe {

class DiffDrive final : public SingleBodySystem {
 public:
  using SingleBodySystem::SingleBodySystem;

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  double sweepDeviation(const State& x, const Control& u, double duration) const override;
  // Every state component is part of the pose.
  int nonPoseDim() const override { return 0; }
  void nonPoseCoordinates(const State& /*x*/, double* /*out*/) const override {}
  // Turn in place to face `to` (or away from it, reversing, when that is quicker), drive
  // straight, turn to its yaw: each piece a whole number of steps at a constant control within
  // the bounds. None for a model with an action set, whose controls are fixed.
  std::optional<std::vector<Control>> exactSteer(const State& from, const State& to) const override;
};

SystemEntry diffDriveEntry();
// The same dynamics with the official BBoE unicycle's model (systems/models/official_unicycle.yaml).
SystemEntry officialUnicycleEntry();

}  // namespace bboe
