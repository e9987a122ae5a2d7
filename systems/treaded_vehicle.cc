#include "systems/treaded_vehicle.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>
#include <utility>

#include "systems/model_reader.h"
#include "systems/base_description.h"

namespace bboe {

namespace embedded {
extern const std::string_view kTreadedVehicleModelYaml;
}

void TreadedVehicle::derivative(const State& x, const Control& u, State& x_dot) const {
  const double forward = 0.5 * (x[3] + x[4]);
  x_dot.resize(5);
  x_dot[0] = forward * std::cos(x[2]);
  x_dot[1] = forward * std::sin(x[2]);
  x_dot[2] = (x[4] - x[3]) / track_width_;
  x_dot[3] = u[0];
  x_dot[4] = u[1];
}

double TreadedVehicle::sweepDeviation(const State& x, const Control& u, double duration) const {
  // Each tread speed changes linearly in time until it saturates, so its largest magnitude is at
  // one of the motion's ends.
  const double left = std::max(std::abs(x[3]), std::abs(saturatedAfter(x, u, 3, 0, duration)));
  const double right = std::max(std::abs(x[4]), std::abs(saturatedAfter(x, u, 4, 1, duration)));
  const double forward = 0.5 * (left + right);
  const double yaw_rate = (left + right) / track_width_;
  const double forward_rate = 0.5 * (std::abs(u[0]) + std::abs(u[1]));
  const double yaw_acceleration = (std::abs(u[0]) + std::abs(u[1])) / track_width_;
  return rigidBodyDeviation(forward_rate + forward * yaw_rate, yaw_rate, yaw_acceleration, turningReach());
}

void TreadedVehicle::nonPoseCoordinates(const State& x, double* out) const {
  out[0] = x[3] / near_scales_[0];
  out[1] = x[4] / near_scales_[1];
}

void TreadedVehicle::hashExtraParameters(std::uint64_t& hash) const {
  SingleBodySystem::hashExtraParameters(hash);
  hashDouble(hash, track_width_);
  for (const double s : near_scales_) hashDouble(hash, s);
}

namespace {

std::unique_ptr<System> makeTreadedVehicle(const YAML::Node& node, const std::string& source) {
  const ModelReader model(node, source);
  model.expectText("dynamics", "treaded");
  SystemDescription d = baseDescription("treaded_vehicle", {"x", "y", "yaw", "v_left", "v_right"}, {"a_left", "a_right"}, {2});
  const double max_speed = model.number("max_tread_vel", NumberRange::kPositive);
  for (int i : {3, 4}) {
    d.state_bounds.lower[i] = -max_speed;
    d.state_bounds.upper[i] = max_speed;
  }
  d.saturated_indices = {3, 4};
  const double max_acc = model.number("max_tread_acc", NumberRange::kPositive);
  d.control_bounds.lower << -max_acc, -max_acc;
  d.control_bounds.upper << max_acc, max_acc;
  d.max_acceleration = max_acc;
  readSharedModelValues(model, d);
  const std::vector<double> scales = model.numbers("near_scales", 2, NumberRange::kPositive);
  return std::make_unique<TreadedVehicle>(std::move(d), PlanarBody::read(model), model.number("track_width", NumberRange::kPositive),
                                          std::array<double, 2>{scales[0], scales[1]});
}

}  // namespace

SystemEntry treadedVehicleEntry() {
  return {"treaded_vehicle", {}, "the official BBoE treaded vehicle: state (x, y, yaw, v_left, v_right), control (a_left, a_right), a 0.4 m disc",
          embedded::kTreadedVehicleModelYaml, makeTreadedVehicle, {}};
}

}  // namespace bboe
