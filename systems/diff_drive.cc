#include "systems/diff_drive.h"

#include <cmath>
#include <memory>
#include <string_view>
#include <tuple>
#include <utility>

#include "systems/model_reader.h"
#include "systems/planar_description.h"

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

namespace {

std::unique_ptr<System> makeDiffDrive(const std::string& name, const YAML::Node& node, const std::string& source) {
  const ModelReader model(node, source);
  model.expectText("dynamics", "unicycle1");
  SystemDescription d = planarDescription(name, {"x", "y", "yaw"}, {"v", "w"}, {2});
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
          }};
}

SystemEntry officialUnicycleEntry() {
  return {"official_unicycle", {}, "the official BBoE unicycle: diff_drive's dynamics, a 0.2 m disc, |v| <= 5, |w| <= pi/2",
          embedded::kOfficialUnicycleModelYaml, [](const YAML::Node& node, const std::string& source) {
            return makeDiffDrive("official_unicycle", node, source);
          }};
}

}  // namespace bboe
