#include "systems/diff_drive.h"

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
extern const std::string_view kDiffDriveModelYaml;
extern const std::string_view kOfficialUnicycleModelYaml;
}

void DiffDrive::derivative(const State& x, const Control& u, State& x_dot) const {
  x_dot.resize(3);
  x_dot[0] = u[0] * std::cos(x[2]);
  x_dot[1] = u[0] * std::sin(x[2]);
  x_dot[2] = u[1];
}

double DiffDrive::sweepDeviation(const State& /*x*/, const Control& u, double /*duration*/) const {
  // (v, w) constant: the centre's acceleration is the centripetal v w.
  return rigidBodyDeviation(std::abs(u[0] * u[1]), std::abs(u[1]), 0.0, turningReach());
}

namespace {

// Rounds a piece's step count up only when it is not already whole (float noise).
constexpr double kWholeStepSlack = 1e-9;

double wrappedAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

// `amount` of one control component at the fastest whole-step rate its bounds allow.
void appendPiece(std::vector<Control>& out, int component, double amount, double lower, double upper, double dt) {
  if (amount == 0.0) return;
  const double rate = amount > 0.0 ? upper : -lower;
  if (rate <= 0.0) return;
  const long steps = std::max(1L, static_cast<long>(std::ceil(std::abs(amount) / (rate * dt) - kWholeStepSlack)));
  Control u = Control::Zero(2);
  u[component] = amount / (static_cast<double>(steps) * dt);
  out.insert(out.end(), static_cast<std::size_t>(steps), u);
}

}  // namespace

std::optional<std::vector<Control>> DiffDrive::exactSteer(const State& from, const State& to) const {
  if (!actionGrid().empty()) return std::nullopt;
  const ControlBounds& b = controlBounds();
  const double dx = to[0] - from[0], dy = to[1] - from[1];
  const double distance = std::hypot(dx, dy);
  auto plan = [&](bool reverse) {
    std::vector<Control> controls;
    if (distance == 0.0) {
      appendPiece(controls, 1, wrappedAngle(to[2] - from[2]), b.lower[1], b.upper[1], dt());
      return controls;
    }
    const double heading = std::atan2(dy, dx) + (reverse ? M_PI : 0.0);
    appendPiece(controls, 1, wrappedAngle(heading - from[2]), b.lower[1], b.upper[1], dt());
    appendPiece(controls, 0, reverse ? -distance : distance, b.lower[0], b.upper[0], dt());
    appendPiece(controls, 1, wrappedAngle(to[2] - heading), b.lower[1], b.upper[1], dt());
    return controls;
  };
  const bool can_forward = b.upper[0] > 0.0, can_reverse = b.lower[0] < 0.0;
  if (distance > 0.0 && !can_forward && !can_reverse) return std::nullopt;
  if ((b.upper[1] <= 0.0 || b.lower[1] >= 0.0)) return std::nullopt;  // cannot turn both ways
  std::vector<Control> best = can_forward || distance == 0.0 ? plan(false) : plan(true);
  if (can_forward && can_reverse && distance > 0.0) {
    std::vector<Control> backward = plan(true);
    if (backward.size() < best.size()) best = std::move(backward);
  }
  return best;
}

namespace {

std::unique_ptr<System> makeDiffDrive(const std::string& name, const YAML::Node& node, const std::string& source) {
  const ModelReader model(node, source);
  model.expectText("dynamics", "unicycle1");
  SystemDescription d = baseDescription(name, {"x", "y", "yaw"}, {"v", "w"}, {2});
  std::tie(d.control_bounds.lower[0], d.control_bounds.upper[0]) = model.interval("min_vel", "max_vel");
  std::tie(d.control_bounds.lower[1], d.control_bounds.upper[1]) =
      model.interval("min_angular_vel", "max_angular_vel");
  d.max_acceleration = model.number("max_acc_abs", NumberRange::kNonNegative);
  d.max_angular_acceleration = model.number("max_angular_acc", NumberRange::kNonNegative);
  readSharedModelValues(model, d);
  return std::make_unique<DiffDrive>(std::move(d), PlanarBody::read(model));
}

}  // namespace

SystemEntry diffDriveEntry() {
  return {"diff_drive", {"unicycle1_v0"}, "first-order unicycle: state (x, y, yaw), control (v, w)",
          embedded::kDiffDriveModelYaml, [](const YAML::Node& node, const std::string& source) {
            return makeDiffDrive("diff_drive", node, source);
          },
          {.in_state = false, .velocities = {{"v", 0, false}, {"w", 1, true}}}};
}

SystemEntry officialUnicycleEntry() {
  return {"official_unicycle", {}, "the official BBoE unicycle: diff_drive's dynamics, a 0.2 m disc, |v| <= 5, |w| <= pi/2",
          embedded::kOfficialUnicycleModelYaml, [](const YAML::Node& node, const std::string& source) {
            return makeDiffDrive("official_unicycle", node, source);
          },
          {.in_state = false, .velocities = {{"v", 0, false}, {"w", 1, true}}}};
}

}  // namespace bboe
