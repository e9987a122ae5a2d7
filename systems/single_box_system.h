#pragma once
// A robot whose footprint is one rectangle centred on (x, y) and aligned with yaw (dynobench's
// unicycles): the footprint, the bounding radius and the shape's share of the parameter hash.

#include "systems/box_body.h"
#include "systems/system.h"

namespace bboe {

class SingleBoxSystem : public System {
 public:
  SingleBoxSystem(SystemDescription description, BoxBody body) : System(std::move(description)), body_(body) {}

  void footprint(const State& x, Footprint& out, double inflation = 0.0) const override {
    out.bodies.resize(1);
    placeOrientedBox(out.bodies[0], x[0], x[1], x[2], body_.length, body_.width, inflation);
  }
  double boundingRadius() const override { return body_.halfDiagonal(); }

 protected:
  void hashExtraParameters(std::uint64_t& hash) const override {
    hashDouble(hash, body_.length);
    hashDouble(hash, body_.width);
  }

 private:
  BoxBody body_;
};

}  // namespace bboe
