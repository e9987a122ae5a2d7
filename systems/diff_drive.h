#pragma once
// The first-order unicycle (dynobench unicycle1_v0): state (x, y, yaw), control (v, w).

#include "systems/single_box_system.h"
#include "systems/system_registry.h"

namespace bboe {

class DiffDrive final : public SingleBoxSystem {
 public:
  using SingleBoxSystem::SingleBoxSystem;

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  // Every state component is part of the pose.
  int nonPoseDim() const override { return 0; }
  void nonPoseCoordinates(const State& /*x*/, double* /*out*/) const override {}
};

SystemEntry diffDriveEntry();

}  // namespace bboe
