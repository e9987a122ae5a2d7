#include "systems/official_car_with_trailer.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>
#include <utility>

#include "framework/core/angles.h"
#include "systems/model_reader.h"
#include "systems/base_description.h"

namespace bboe {

namespace embedded {
extern const std::string_view kOfficialCarWithTrailerModelYaml;
}

void OfficialCarWithTrailer::derivative(const State& x, const Control& u, State& x_dot) const {
  const double v = x[3];
  const double steer = x[4];
  x_dot.resize(6);
  x_dot[0] = v * std::cos(x[2]) * std::cos(steer);
  x_dot[1] = v * std::sin(x[2]) * std::cos(steer);
  x_dot[2] = v * std::sin(steer);
  x_dot[3] = u[0];
  x_dot[4] = u[1];
  x_dot[5] = v * std::sin(x[2] - x[5]);
}

double OfficialCarWithTrailer::sweepDeviation(const State& x, const Control& u, double duration) const {
  // Speed and steering change linearly in time until they saturate: their largest magnitudes are
  // at the motion's ends, and |sin steer| <= min(1, |steer|).
  const double v = std::max(std::abs(x[3]), std::abs(saturatedAfter(x, u, 3, 0, duration)));
  const double sin_steer = std::min(1.0, std::max(std::abs(x[4]), std::abs(saturatedAfter(x, u, 4, 1, duration))));
  const double yaw_rate = v * sin_steer;
  // The centre moves at v cos(steer): its rate of change is at most |a| + v |steer_rate|.
  const double speed_rate = std::abs(u[0]) + v * std::abs(u[1]);
  const double yaw_acceleration = std::abs(u[0]) * sin_steer + v * std::abs(u[1]);
  return rigidBodyDeviation(speed_rate + v * yaw_rate, yaw_rate, yaw_acceleration, turningReach());
}

void OfficialCarWithTrailer::nonPoseCoordinates(const State& x, double* out) const {
  out[0] = x[3] / near_scales_[0];
  out[1] = x[4] / near_scales_[1];
  out[2] = angleDifference(x[2], x[5]) / near_scales_[2];
}

void OfficialCarWithTrailer::hashExtraParameters(std::uint64_t& hash) const {
  SingleBodySystem::hashExtraParameters(hash);
  for (const double s : near_scales_) hashDouble(hash, s);
}

namespace {

std::unique_ptr<System> makeOfficialCarWithTrailer(const YAML::Node& node, const std::string& source) {
  const ModelReader model(node, source);
  model.expectText("dynamics", "official_car_with_trailer");
  SystemDescription d = baseDescription("official_car_with_trailer", {"x", "y", "yaw", "v", "steer", "yaw1"},
                                          {"a", "steer_rate"}, {2, 5});
  const double max_speed = model.number("max_vel", NumberRange::kPositive);
  const double max_steer = model.number("max_steering_abs", NumberRange::kPositive);
  d.state_bounds.lower[3] = -max_speed;
  d.state_bounds.upper[3] = max_speed;
  d.state_bounds.lower[4] = -max_steer;
  d.state_bounds.upper[4] = max_steer;
  d.saturated_indices = {3, 4};
  const double max_acc = model.number("max_acc_abs", NumberRange::kPositive);
  const double max_steer_rate = model.number("max_steering_rate_abs", NumberRange::kPositive);
  d.control_bounds.lower << -max_acc, -max_steer_rate;
  d.control_bounds.upper << max_acc, max_steer_rate;
  d.max_acceleration = max_acc;
  readSharedModelValues(model, d);
  const std::vector<double> scales = model.numbers("near_scales", 3, NumberRange::kPositive);
  return std::make_unique<OfficialCarWithTrailer>(std::move(d), PlanarBody::read(model),
                                                  std::array<double, 3>{scales[0], scales[1], scales[2]});
}

}  // namespace

SystemEntry officialCarWithTrailerEntry() {
  return {"official_car_with_trailer", {},
          "the official BBoE car with trailer: state (x, y, yaw, v, steer, yaw1), control (a, steer_rate), a 0.4 m disc",
          embedded::kOfficialCarWithTrailerModelYaml, makeOfficialCarWithTrailer, {}};
}

}  // namespace bboe
