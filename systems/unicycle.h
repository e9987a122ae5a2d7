#pragma once
// The second-order unicycle (dynobench unicycle2_v0): state (x, y, yaw, v, w), control (a, alpha).

#include "systems/box_body.h"
#include "systems/system.h"
#include "systems/system_registry.h"

namespace bboe {

class Unicycle final : public System {
 public:
  Unicycle(SystemDescription description, BoxBody body);

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  // The velocities (v, w) do not change under a pose transform.
  int nonPoseDim() const override { return 2; }
  void nonPoseCoordinates(const State& x, double* out) const override;
  void footprint(const State& x, Footprint& out, double inflation = 0.0) const override;
  double boundingRadius() const override { return body_.halfDiagonal(); }

 protected:
  void hashExtraParameters(std::uint64_t& hash) const override;

 private:
  BoxBody body_;
};

SystemEntry unicycleEntry();

}  // namespace bboe
