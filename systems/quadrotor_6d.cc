#include "systems/quadrotor_6d.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>
#include <utility>

#include "systems/model_reader.h"
#include "systems/base_description.h"

namespace bboe {

namespace embedded {
extern const std::string_view kQuadrotor6dModelYaml;
}

void Quadrotor6D::derivative(const State& x, const Control& u, State& x_dot) const {
  x_dot.resize(6);
  x_dot.head<3>() = x.segment<3>(3);
  x_dot.tail<3>() = u.head<3>();
}

double Quadrotor6D::sweepDeviation(const State& /*x*/, const Control& u, double /*duration*/) const {
  // The sphere only translates, accelerating by |u| at most (less on a saturated axis).
  return rigidBodyDeviation(u.head<3>().norm(), 0.0, 0.0, 0.0);
}

void Quadrotor6D::nonPoseCoordinates(const State& x, double* out) const {
  for (int i = 0; i < 3; ++i) out[i] = x[3 + i] / near_scale_;
}

void Quadrotor6D::footprint(const State& x, Footprint& out, double inflation) const {
  out.bodies.clear();
  out.spheres.assign(1, Sphere{{x[0], x[1], x[2]}, radius_ + inflation});
}

void Quadrotor6D::hashExtraParameters(std::uint64_t& hash) const {
  hashDouble(hash, radius_);
  hashDouble(hash, near_scale_);
}

namespace {

std::unique_ptr<System> makeQuadrotor6d(const YAML::Node& node, const std::string& source) {
  const ModelReader model(node, source);
  model.expectText("dynamics", "double_integrator_3d");
  SystemDescription d = baseDescription("quadrotor_6d", {"x", "y", "z", "vx", "vy", "vz"}, {"ax", "ay", "az"}, {});
  d.placement = Placement::kSpatial;
  const double max_vel = model.number("max_vel", NumberRange::kPositive);
  const double max_acc = model.number("max_acc", NumberRange::kPositive);
  for (int i = 3; i < 6; ++i) {
    d.state_bounds.lower[i] = -max_vel;
    d.state_bounds.upper[i] = max_vel;
    d.saturated_indices.push_back(i);
  }
  d.control_bounds.lower = Control::Constant(3, -max_acc);
  d.control_bounds.upper = Control::Constant(3, max_acc);
  d.max_acceleration = max_acc;
  readSharedModelValues(model, d);
  return std::make_unique<Quadrotor6D>(std::move(d), model.number("radius", NumberRange::kPositive),
                                       model.number("near_scale", NumberRange::kPositive));
}

}  // namespace

SystemEntry quadrotor6dEntry() {
  return {"quadrotor_6d", {}, "the official BBoE quadrotor: a 3-D double integrator, state (x, y, z, vx, vy, vz), control (ax, ay, az)",
          embedded::kQuadrotor6dModelYaml, makeQuadrotor6d, {}};
}

}  // namespace bboe
