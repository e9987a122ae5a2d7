#pragma once
// The official BBoE implementation's treaded vehicle (src/Agents/TreadedVehicle.py of
// github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT): second order, state
// (x, y, yaw, v_left, v_right), control (a_left, a_right), a 0.4 m disc.

#include <array>

#include "systems/single_body_system.h"
#include "systems/system_registry.h"

namespace bboe {

class TreadedVehicle final : public SingleBodySystem {
 public:
  // `near_scales` divide the tread speeds before the near-edge ball (the official kd-tree
  // divides both by the maximum speed).
  TreadedVehicle(SystemDescription description, PlanarBody body, double track_width, std::array<double, 2> near_scales)
      : SingleBodySystem(std::move(description), body), track_width_(track_width), near_scales_(near_scales) {}

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  double sweepDeviation(const State& x, const Control& u, double duration) const override;
  // The tread speeds, scaled: invariant under a pose transform.
  int nonPoseDim() const override { return 2; }
  void nonPoseCoordinates(const State& x, double* out) const override;

 protected:
  void hashExtraParameters(std::uint64_t& hash) const override;

 private:
  double track_width_;
  std::array<double, 2> near_scales_;
};

SystemEntry treadedVehicleEntry();

}  // namespace bboe
