#pragma once
// A robot whose footprint is one body centred on (x, y): a rectangle aligned with yaw
// (dynobench's unicycles, `shape: box` with `size: [length, width]`) or a disc (the official
// BBoE unicycle, `shape: circle` with `radius`). The footprint, the bounding radius and the
// shape's share of the parameter hash.

#include <string>

#include "framework/geometry/circle_polygon.h"
#include "systems/box_body.h"
#include "systems/system.h"

namespace bboe {

struct PlanarBody {
  enum class Shape { kBox, kCircle };
  Shape shape = Shape::kBox;
  BoxBody box;         // kBox
  double radius = 0.0;  // kCircle

  static PlanarBody read(const ModelReader& model) {
    const std::string shape = model.text("shape");
    if (shape == "box") return {Shape::kBox, BoxBody::read(model, "size"), 0.0};
    if (shape == "circle") return {Shape::kCircle, {}, model.number("radius", NumberRange::kPositive)};
    model.fail("shape", "expected box or circle, got \"" + shape + "\"");
  }
};

class SingleBodySystem : public System {
 public:
  SingleBodySystem(SystemDescription description, PlanarBody body) : System(std::move(description)), body_(body) {}

  void footprint(const State& x, Footprint& out, double inflation = 0.0) const override {
    out.bodies.resize(1);
    if (body_.shape == PlanarBody::Shape::kBox) {
      placeOrientedBox(out.bodies[0], x[0], x[1], x[2], body_.box.length, body_.box.width, inflation);
    } else {
      // A disc does not turn with yaw: the polygon's orientation stays fixed.
      placeCircumscribedPolygon<kBodyCircleSides>(out.bodies[0], x[0], x[1], body_.radius + inflation);
    }
  }
  double boundingRadius() const override {
    if (body_.shape == PlanarBody::Shape::kBox) return body_.box.halfDiagonal();
    return body_.radius / std::cos(std::numbers::pi / kBodyCircleSides) + 1e-9;
  }

 protected:
  // How far the body reaches from (x, y) where it turns with yaw: the box's corners; a disc's
  // polygon keeps its orientation, so nothing of it turns.
  double turningReach() const { return body_.shape == PlanarBody::Shape::kBox ? body_.box.halfDiagonal() : 0.0; }

  void hashExtraParameters(std::uint64_t& hash) const override {
    if (body_.shape == PlanarBody::Shape::kBox) {
      hashDouble(hash, body_.box.length);
      hashDouble(hash, body_.box.width);
    } else {
      hashDouble(hash, -1.0);  // no box has a negative length: shapes never hash alike
      hashDouble(hash, body_.radius);
    }
  }

 private:
  PlanarBody body_;
};

}  // namespace bboe
