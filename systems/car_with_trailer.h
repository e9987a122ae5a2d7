#pragma once
// A car pulling one trailer (dynobench car1_v0, dynamics car_with_trailers):
// state (x, y, yaw0, yaw1) with (x, y) the car's rear axle, control (v, phi).

#include "systems/box_body.h"
#include "systems/system.h"
#include "systems/system_registry.h"

namespace bboe {

struct CarWithTrailerParameters {
  double wheelbase = 0.0;       // l
  double hitch_length = 0.0;    // d, from (x, y) to the trailer's centre
  double max_hitch_angle = 0.0;  // jackknife limit on |yaw0 - yaw1|
  BoxBody car;
  BoxBody trailer;
};

class CarWithTrailer final : public System {
 public:
  CarWithTrailer(SystemDescription description, CarWithTrailerParameters parameters);

  void derivative(const State& x, const Control& u, State& x_dot) const override;
  double sweepDeviation(const State& x, const Control& u, double duration) const override;
  // The hitch angle yaw0 - yaw1 (wrapped) does not change under a pose transform.
  int nonPoseDim() const override { return 1; }
  void nonPoseCoordinates(const State& x, double* out) const override;
  // Body 0 is the car, body 1 the trailer.
  void footprint(const State& x, Footprint& out, double inflation = 0.0) const override;
  double boundingRadius() const override;

  const CarWithTrailerParameters& parameters() const { return p_; }

 protected:
  void hashExtraParameters(std::uint64_t& hash) const override;
  // Refuses jackknifed states: |wrap(yaw0 - yaw1)| beyond the hitch limit.
  bool satisfiesStateConstraints(const State& x) const override;

 private:
  CarWithTrailerParameters p_;
};

SystemEntry carWithTrailerEntry();

}  // namespace bboe
