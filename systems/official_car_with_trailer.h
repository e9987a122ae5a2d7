#pragma once
// The official BBoE implementation's car with trailer (src/Agents/CarWithTrailer.py of
// github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT): second order, state
// (x, y, yaw, v, steer, yaw1), control (a, steer_rate); a 0.4 m disc at (x, y) is all that is
// collision-checked (the trailer is not), and there is no jackknife limit. Not dynobench's
// car1_v0 (`car_with_trailer`), which is first order with two boxes.

#include <array>

#include "systems/single_body_system.h"
#include "systems/system_registry.h"

namespace bboe {

class OfficialCarWithTrailer final : public SingleBodySystem {
 public:
  // `near_scales` divide (v, steer, hitch angle) before the near-edge ball, as the official
  // kd-tree divides by (max speed, max steering, pi).
  OfficialCarWithTrailer(SystemDescription description, PlanarBody body, std::array<double, 3> near_scales)
      : SingleBodySystem(std::move(description), body), near_scales_(near_scales) {}

  // Wheelbase and hitch length are 1, as in the official equations.
  void derivative(const State& x, const Control& u, State& x_dot) const override;
  double sweepDeviation(const State& x, const Control& u, double duration) const override;
  // (v, steer, wrap(yaw - yaw1)), scaled: invariant under a pose transform.
  int nonPoseDim() const override { return 3; }
  void nonPoseCoordinates(const State& x, double* out) const override;

 protected:
  void hashExtraParameters(std::uint64_t& hash) const override;

 private:
  std::array<double, 3> near_scales_;
};

SystemEntry officialCarWithTrailerEntry();

}  // namespace bboe
