#include "systems/system.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "framework/core/angles.h"

namespace bboe {

namespace {

constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

}  // namespace

System::System(SystemDescription description) : d_(std::move(description)) {}

State System::step(const State& x, const Control& u) const { return stepBy(x, u, d_.dt); }

State System::stepBy(const State& x, const Control& u, double h) const {
  State k1(d_.state_dim), k2(d_.state_dim), k3(d_.state_dim), k4(d_.state_dim);
  if (d_.integrator == Integrator::kEuler) {
    derivative(d_.saturated_indices.empty() ? x : saturated(x), u, k1);
    State next = x + h * k1;
    for (int a : d_.angle_indices) next[a] = wrapAngle(next[a]);
    return d_.saturated_indices.empty() ? next : saturated(next);
  }
  if (d_.saturated_indices.empty()) {
    derivative(x, u, k1);
    derivative(x + 0.5 * h * k1, u, k2);
    derivative(x + 0.5 * h * k2, u, k3);
    derivative(x + h * k3, u, k4);
  } else {
    derivative(saturated(x), u, k1);
    derivative(saturated(x + 0.5 * h * k1), u, k2);
    derivative(saturated(x + 0.5 * h * k2), u, k3);
    derivative(saturated(x + h * k3), u, k4);
  }
  State next = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  for (int a : d_.angle_indices) next[a] = wrapAngle(next[a]);
  return d_.saturated_indices.empty() ? next : saturated(next);
}

namespace {

// Far above RK4's local error per step for these models (rates of order 1 per second, dt = 0.1 s:
// below 1e-7 m) and the rounding of grown footprint vertices.
constexpr double kEndSlack = 1e-5;

}  // namespace

double System::rigidBodyDeviation(double reference_acceleration, double yaw_rate, double yaw_acceleration,
                                  double reach) const {
  const double h2 = d_.dt * d_.dt;
  // An Euler model (dynobench's types) defines its states only; between two of them every
  // component moves linearly in time, as OMPL interpolates states and as its steps move them.
  // The reference point then runs on its chord, and only the turning bends a body point's path.
  if (d_.integrator == Integrator::kEuler) return h2 / 8.0 * yaw_rate * yaw_rate * reach + kEndSlack;
  const double chord = h2 / 8.0 * (reference_acceleration + (yaw_acceleration + yaw_rate * yaw_rate) * reach);
  // RK4 clamps a saturated velocity in every stage, so when it saturates within a step the
  // step's end is off the exact clamped flow by up to dt^2/24 times the accelerations.
  const double saturation =
      d_.saturated_indices.empty() ? 0.0 : h2 / 24.0 * (reference_acceleration + yaw_acceleration * reach);
  return chord + saturation + kEndSlack;
}

State System::saturated(State x) const {
  for (int i : d_.saturated_indices) x[i] = std::clamp(x[i], d_.state_bounds.lower[i], d_.state_bounds.upper[i]);
  return x;
}

State System::difference(const State& a, const State& b) const {
  State delta = a - b;
  for (int i : d_.angle_indices) delta[i] = angleDifference(a[i], b[i]);
  return delta;
}

State System::wrapped(State x) const {
  for (int i : d_.angle_indices) x[i] = wrapAngle(x[i]);
  return x;
}

double System::distance(const State& a, const State& b) const {
  return difference(a, b).cwiseProduct(d_.distance_weights).norm();
}

double positionDistance(const State& a, const State& b, Placement placement) {
  if (placement == Placement::kSpatial) return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

double System::positionDistance(const State& a, const State& b) const { return bboe::positionDistance(a, b, d_.placement); }

bool System::stateInBounds(const State& x) const {
  return x.size() == d_.state_dim && x.allFinite() && d_.state_bounds.contains(x) && satisfiesStateConstraints(x);
}

bool System::controlInBounds(const Control& u) const {
  return u.size() == d_.control_dim && u.allFinite() && d_.control_bounds.contains(u);
}

State System::transform(const State& local, const Pose& pose) const {
  if (spatial()) {
    State world = local;
    world[0] += pose.x;
    world[1] += pose.y;
    world[2] += pose.z;
    return world;
  }
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  State world = local;
  world[0] = pose.x + c * local[0] - s * local[1];
  world[1] = pose.y + s * local[0] + c * local[1];
  for (int a : d_.angle_indices) world[a] = wrapAngle(local[a] + pose.yaw);
  rotateNonPose(world, pose.yaw);
  return world;
}

State System::inverseTransform(const State& world, const Pose& pose) const {
  if (spatial()) {
    State local = world;
    local[0] -= pose.x;
    local[1] -= pose.y;
    local[2] -= pose.z;
    return local;
  }
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const double dx = world[0] - pose.x;
  const double dy = world[1] - pose.y;
  State local = world;
  local[0] = c * dx + s * dy;
  local[1] = -s * dx + c * dy;
  for (int a : d_.angle_indices) local[a] = angleDifference(world[a], pose.yaw);
  rotateNonPose(local, -pose.yaw);
  return local;
}

std::uint64_t System::parameterHash() const {
  std::uint64_t hash = kFnvOffsetBasis;
  hashBytes(hash, d_.name.data(), d_.name.size());
  hashBytes(hash, &d_.state_dim, sizeof d_.state_dim);
  hashBytes(hash, &d_.control_dim, sizeof d_.control_dim);
  for (int i = 0; i < d_.state_dim; ++i) {
    hashDouble(hash, d_.state_bounds.lower[i]);
    hashDouble(hash, d_.state_bounds.upper[i]);
  }
  for (int i = 0; i < d_.control_dim; ++i) {
    hashDouble(hash, d_.control_bounds.lower[i]);
    hashDouble(hash, d_.control_bounds.upper[i]);
  }
  hashDouble(hash, d_.dt);
  hashBytes(hash, &d_.min_edge_steps, sizeof d_.min_edge_steps);
  hashBytes(hash, &d_.max_edge_steps, sizeof d_.max_edge_steps);
  for (int i = 0; i < d_.state_dim; ++i) hashDouble(hash, d_.distance_weights[i]);
  for (int i : d_.saturated_indices) hashBytes(hash, &i, sizeof i);
  hashBytes(hash, &d_.integrator, sizeof d_.integrator);
  // Only when spatial, so that the planar models keep their hash and their cached bundles.
  if (spatial()) hashBytes(hash, &d_.placement, sizeof d_.placement);
  hashBytes(hash, &d_.bundle_edges, sizeof d_.bundle_edges);
  // Only when set, so that the models without it keep their hash and their cached bundles.
  for (const double f : d_.bundle_extreme_fractions) hashDouble(hash, f);
  for (const std::vector<double>& values : d_.action_grid) {
    const std::size_t count = values.size();
    hashBytes(hash, &count, sizeof count);
    for (const double v : values) hashDouble(hash, v);
  }
  hashExtraParameters(hash);
  return hash;
}

void System::hashBytes(std::uint64_t& hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= kFnvPrime;
  }
}

Polygon System::orientedBox(double cx, double cy, double yaw, double length, double width, double inflation) {
  Polygon box;
  placeOrientedBox(box, cx, cy, yaw, length, width, inflation);
  return box;
}

void System::placeOrientedBox(Polygon& out, double cx, double cy, double yaw, double length, double width,
                              double inflation) {
  const double half_length = 0.5 * length + inflation;
  const double half_width = 0.5 * width + inflation;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  // Corners in the body frame, counter-clockwise from rear right.
  const double corners[4][2] = {
      {-half_length, -half_width}, {half_length, -half_width}, {half_length, half_width}, {-half_length, half_width}};
  out.vertices.resize(4);
  for (int i = 0; i < 4; ++i) {
    out.vertices[i] = {cx + c * corners[i][0] - s * corners[i][1], cy + s * corners[i][0] + c * corners[i][1]};
  }
}

}  // namespace bboe
