#include "systems/car_with_trailer.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string_view>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "framework/core/angles.h"
#include "systems/model_reader.h"
#include "systems/base_description.h"

namespace bboe {

namespace embedded {
extern const std::string_view kCarWithTrailerModelYaml;
}

CarWithTrailer::CarWithTrailer(SystemDescription description, CarWithTrailerParameters parameters)
    : System(std::move(description)), p_(parameters) {}

void CarWithTrailer::derivative(const State& x, const Control& u, State& x_dot) const {
  const double v = u[0];
  x_dot.resize(4);
  x_dot[0] = v * std::cos(x[2]);
  x_dot[1] = v * std::sin(x[2]);
  x_dot[2] = v / p_.wheelbase * std::tan(u[1]);
  x_dot[3] = v / p_.hitch_length * std::sin(x[2] - x[3]);
}

double CarWithTrailer::sweepDeviation(const State& /*x*/, const Control& u, double /*duration*/) const {
  const double v = std::abs(u[0]);
  const double car_yaw_rate = v * std::abs(std::tan(u[1])) / p_.wheelbase;
  const double car = rigidBodyDeviation(v * car_yaw_rate, car_yaw_rate, 0.0, p_.car.halfDiagonal());
  // The trailer turns about the hitch at (x, y), whose acceleration is the car's centripetal
  // v * car_yaw_rate: yaw1' = v/d sin(yaw0 - yaw1), so |yaw1'| <= v/d and
  // |yaw1''| <= v/d (|yaw0'| + |yaw1'|).
  const double trailer_yaw_rate = v / p_.hitch_length;
  const double trailer_yaw_acceleration = trailer_yaw_rate * (car_yaw_rate + trailer_yaw_rate);
  const double trailer_reach = std::hypot(p_.hitch_length + 0.5 * p_.trailer.length, 0.5 * p_.trailer.width);
  const double trailer =
      rigidBodyDeviation(v * car_yaw_rate, trailer_yaw_rate, trailer_yaw_acceleration, trailer_reach);
  return std::max(car, trailer);
}

void CarWithTrailer::nonPoseCoordinates(const State& x, double* out) const { out[0] = angleDifference(x[2], x[3]); }

void CarWithTrailer::footprint(const State& x, Footprint& out, double inflation) const {
  out.bodies.resize(2);
  placeOrientedBox(out.bodies[0], x[0], x[1], x[2], p_.car.length, p_.car.width, inflation);
  const double trailer_x = x[0] - p_.hitch_length * std::cos(x[3]);
  const double trailer_y = x[1] - p_.hitch_length * std::sin(x[3]);
  placeOrientedBox(out.bodies[1], trailer_x, trailer_y, x[3], p_.trailer.length, p_.trailer.width, inflation);
}

double CarWithTrailer::boundingRadius() const {
  // The trailer's farthest corners sit hitch_length + length/2 behind (x, y), width/2 aside.
  const double trailer = std::hypot(p_.hitch_length + 0.5 * p_.trailer.length, 0.5 * p_.trailer.width);
  return std::max(p_.car.halfDiagonal(), trailer);
}

void CarWithTrailer::hashExtraParameters(std::uint64_t& hash) const {
  for (double v : {p_.wheelbase, p_.hitch_length, p_.max_hitch_angle, p_.car.length, p_.car.width,
                   p_.trailer.length, p_.trailer.width}) {
    hashDouble(hash, v);
  }
}

bool CarWithTrailer::satisfiesStateConstraints(const State& x) const {
  return std::abs(angleDifference(x[2], x[3])) <= p_.max_hitch_angle;
}

namespace {

std::unique_ptr<System> makeCarWithTrailer(const YAML::Node& node, const std::string& source) {
  const ModelReader model(node, source);
  model.expectText("dynamics", "car_with_trailers");
  model.expectText("shape", "box");
  model.expectText("shape_trailer", "box");
  if (model.number("num_trailers") != 1.0) model.fail("num_trailers", "only one trailer is supported");

  SystemDescription d = baseDescription("car_with_trailer", {"x", "y", "yaw0", "yaw1"}, {"v", "phi"}, {2, 3});
  std::tie(d.control_bounds.lower[0], d.control_bounds.upper[0]) = model.interval("min_vel", "max_vel");
  const double max_steering = model.number("max_steering_abs", NumberRange::kNonNegative);
  if (max_steering >= 0.5 * std::numbers::pi) model.fail("max_steering_abs", "must be below pi/2 (tan diverges)");
  d.control_bounds.lower[1] = -max_steering;
  d.control_bounds.upper[1] = max_steering;
  d.max_acceleration = model.number("max_acc_abs", NumberRange::kNonNegative);
  readSharedModelValues(model, d);

  CarWithTrailerParameters p;
  p.wheelbase = model.number("l", NumberRange::kPositive);
  p.hitch_length = model.numbers("hitch_lengths", 1, NumberRange::kPositive)[0];
  p.max_hitch_angle = model.number("diff_max_abs", NumberRange::kNonNegative);
  if (p.max_hitch_angle > std::numbers::pi) {
    model.fail("diff_max_abs", fmt::format("{} exceeds pi", p.max_hitch_angle));
  }
  p.car = BoxBody::read(model, "size");
  p.trailer = BoxBody::read(model, "size_trailer");
  return std::make_unique<CarWithTrailer>(std::move(d), p);
}

}  // namespace

SystemEntry carWithTrailerEntry() {
  return {"car_with_trailer", {"car1_v0"}, "car pulling one trailer: state (x, y, yaw0, yaw1), control (v, phi)",
          embedded::kCarWithTrailerModelYaml, makeCarWithTrailer,
          // The steering angle is no velocity: a retimed step keeps it.
          {.in_state = false, .velocities = {{"v", 0, false}}}};
}

}  // namespace bboe
