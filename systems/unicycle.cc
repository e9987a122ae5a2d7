#include "systems/unicycle.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>
#include <tuple>
#include <utility>

#include "systems/model_reader.h"
#include "systems/base_description.h"

namespace bboe {

namespace embedded {
extern const std::string_view kUnicycleModelYaml;
}

void Unicycle::derivative(const State& x, const Control& u, State& x_dot) const {
  x_dot.resize(5);
  x_dot[0] = x[3] * std::cos(x[2]);
  x_dot[1] = x[3] * std::sin(x[2]);
  x_dot[2] = x[4];
  x_dot[3] = u[0];
  x_dot[4] = u[1];
}

double Unicycle::sweepDeviation(const State& x, const Control& u, double duration) const {
  // v and w change linearly in time, so their largest magnitudes are at the motion's ends.
  const double v = std::max(std::abs(x[3]), std::abs(x[3] + u[0] * duration));
  const double w = std::max(std::abs(x[4]), std::abs(x[4] + u[1] * duration));
  return rigidBodyDeviation(std::abs(u[0]) + v * w, w, std::abs(u[1]), turningReach());
}

void Unicycle::nonPoseCoordinates(const State& x, double* out) const {
  out[0] = x[3];
  out[1] = x[4];
}

namespace {

std::unique_ptr<System> makeUnicycle(const YAML::Node& node, const std::string& source) {
  const ModelReader model(node, source);
  model.expectText("dynamics", "unicycle2");
  SystemDescription d = baseDescription("unicycle", {"x", "y", "yaw", "v", "w"}, {"a", "alpha"}, {2});
  std::tie(d.state_bounds.lower[3], d.state_bounds.upper[3]) = model.interval("min_vel", "max_vel");
  std::tie(d.state_bounds.lower[4], d.state_bounds.upper[4]) = model.interval("min_angular_vel", "max_angular_vel");
  const double max_acc = model.number("max_acc_abs", NumberRange::kNonNegative);
  const double max_angular_acc = model.number("max_angular_acc", NumberRange::kNonNegative);
  d.control_bounds.lower << -max_acc, -max_angular_acc;
  d.control_bounds.upper << max_acc, max_angular_acc;
  d.max_acceleration = max_acc;
  d.max_angular_acceleration = max_angular_acc;
  readSharedModelValues(model, d);
  return std::make_unique<Unicycle>(std::move(d), PlanarBody::read(model));
}

}  // namespace

SystemEntry unicycleEntry() {
  return {"unicycle", {"unicycle2_v0"}, "second-order unicycle: state (x, y, yaw, v, w), control (a, alpha)",
          embedded::kUnicycleModelYaml, makeUnicycle, {.in_state = true, .velocities = {{"v", 3, false}, {"w", 4, true}}}};
}

}  // namespace bboe
