#pragma once
// The official BBoE implementation's quadrotor (src/Agents/QuadCopter6D.py of
// github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT): a 3-D double integrator,
// state (x, y, z, vx, vy, vz), control (ax, ay, az), each velocity component saturated at its
// bound, a sphere of the model's radius. Spatial: its edges are placed by translation only.

#include "systems/system.h"
#include "systems/system_registry.h"

namespace bboe {

class Quadrotor6D final : public System {
 public:
  // `near_scale` divides every velocity component before the near-edge ball.
  Quadrotor6D(SystemDescription description, double radius, double near_scale)
      : System(std::move(description)), radius_(radius), near_scale_(near_scale) {}

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  double sweepDeviation(const State& x, const Control& u, double duration) const override;
  // The velocity, scaled: a translation leaves it unchanged.
  int nonPoseDim() const override { return 3; }
  void nonPoseCoordinates(const State& x, double* out) const override;
  void footprint(const State& x, Footprint& out, double inflation = 0.0) const override;
  double boundingRadius() const override { return radius_; }

 protected:
  void hashExtraParameters(std::uint64_t& hash) const override;

 private:
  double radius_;
  double near_scale_;
};

SystemEntry quadrotor6dEntry();

}  // namespace bboe
