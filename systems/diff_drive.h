#pragma once
// The first-order unicycle (dynobench unicycle1_v0): state (x, y, yaw), control (v, w).

#include "systems/box_body.h"
#include "systems/system.h"
#include "systems/system_registry.h"

namespace bboe {

class DiffDrive final : public System {
 public:
  DiffDrive(SystemDescription description, BoxBody body);

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  // Every state component is part of the pose.
  int nonPoseDim() const override { return 0; }
  void nonPoseCoordinates(const State& /*x*/, double* /*out*/) const override {}
  void footprint(const State& x, Footprint& out, double inflation = 0.0) const override;
  double boundingRadius() const override { return body_.halfDiagonal(); }

 protected:
  void hashExtraParameters(std::uint64_t& hash) const override;

 private:
  BoxBody body_;
};

SystemEntry diffDriveEntry();

}  // namespace bboe
