#include "framework/smoothing/retiming.h"

#include <algorithm>
#include <cmath>

namespace bboe {

namespace {

// Relative slack when rounding the travel time up to whole steps.
constexpr double kWholeStepSlack = 1e-9;

// The input's constant-control steps overlapping the path stretch [a, b], with their overlap.
template <typename Visit>
void forEachOverlap(const InputPath& path, double a, double b, Visit visit) {
  const long steps = static_cast<long>(path.controls.size());
  for (long i = std::max(0L, static_cast<long>(std::floor(a / path.dt)) - 1); i < steps; ++i) {
    const double lo = static_cast<double>(i) * path.dt;
    if (lo >= b) break;
    const double overlap = std::min(b, lo + path.dt) - std::max(a, lo);
    if (overlap > 0.0) visit(path.controls[static_cast<std::size_t>(i)], overlap);
  }
}

// A steering angle keeps the yaw rate v tan(phi) / l averaged over the stretch, so the heading
// after a step that straddles two input segments matches the input's; with the direction of
// travel changing inside the stretch, the dominant segment's angle is kept.
double blendedSteering(const InputPath& path, double a, double b, int velocity, int steering) {
  double turn = 0.0, travel = 0.0, dominant_overlap = -1.0, dominant = 0.0;
  bool forward = false, backward = false;
  forEachOverlap(path, a, b, [&](const Control& u, double overlap) {
    turn += overlap * u[velocity] * std::tan(u[steering]);
    travel += overlap * u[velocity];
    forward |= u[velocity] > 0.0;
    backward |= u[velocity] < 0.0;
    if (overlap > dominant_overlap) {
      dominant_overlap = overlap;
      dominant = u[steering];
    }
  });
  if (forward != backward) return std::atan(turn / travel);
  return dominant;
}

std::vector<Control> firstOrderControls(const System& system, const InputPath& path, const VelocityLayout& layout,
                                        const StepTimes& times) {
  const ControlBounds& bounds = system.controlBounds();
  std::vector<Control> controls;
  for (std::size_t k = 0; k + 1 < times.tau.size(); ++k) {
    const double a = times.tau[k], b = times.tau[k + 1];
    Control u = Control::Zero(system.controlDim());
    forEachOverlap(path, a, b, [&](const Control& input, double overlap) {
      for (const VelocityChannel& ch : layout.channels) u[ch.index] += overlap * input[ch.index] / path.dt;
    });
    for (int s : layout.steering_controls) u[s] = blendedSteering(path, a, b, layout.channels[0].index, s);
    // Averages of in-bound values stay in bounds but for float rounding.
    controls.push_back(u.cwiseMax(bounds.lower).cwiseMin(bounds.upper));
  }
  return controls;
}

std::vector<Control> secondOrderControls(const System& system, const InputPath& path, const VelocityLayout& layout,
                                         const StepTimes& times) {
  const std::size_t channels = layout.channels.size();
  const double last_node = static_cast<double>(path.controls.size());
  // The input's velocity at tau (piecewise linear between its step boundaries) times the speed.
  auto velocityAt = [&](std::size_t k) {
    const double node = std::clamp(times.tau[k] / path.dt, 0.0, last_node);
    const std::size_t j = std::min(static_cast<std::size_t>(node), path.controls.size() - 1);
    const double fraction = node - static_cast<double>(j);
    std::vector<double> v(channels);
    for (std::size_t c = 0; c < channels; ++c) {
      const int i = layout.channels[c].index;
      v[c] = ((1.0 - fraction) * path.states[j][i] + fraction * path.states[j + 1][i]) * times.speed[k];
    }
    return v;
  };
  std::vector<double> previous(channels);
  for (std::size_t c = 0; c < channels; ++c) previous[c] = path.states.front()[layout.channels[c].index];
  std::vector<Control> controls;
  auto accelerateTo = [&](const std::vector<double>& next) {
    Control u = Control::Zero(system.controlDim());
    for (std::size_t c = 0; c < channels; ++c) u[static_cast<int>(c)] = (next[c] - previous[c]) / path.dt;
    controls.push_back(u);
    previous = next;
  };
  for (std::size_t k = 1; k < times.tau.size(); ++k) accelerateTo(velocityAt(k));
  if (std::any_of(previous.begin(), previous.end(), [](double v) { return v != 0.0; })) {
    accelerateTo(std::vector<double>(channels, 0.0));
  }
  return controls;
}

}  // namespace

StepTimes sampleSteps(const std::vector<double>& node_tau, const std::vector<double>& node_speed, double dt) {
  const std::size_t nodes = node_tau.size();
  std::vector<double> node_time(nodes, 0.0);
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    node_time[j + 1] = node_time[j] + 2.0 * (node_tau[j + 1] - node_tau[j]) / (node_speed[j] + node_speed[j + 1]);
  }
  const double total = node_time.back();
  const long steps = std::max(1L, static_cast<long>(std::ceil(total / dt * (1.0 - kWholeStepSlack))));
  const double stretch = total / (static_cast<double>(steps) * dt);

  StepTimes times;
  std::size_t j = 0;
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * total / static_cast<double>(steps);
    while (j + 2 < nodes && node_time[j + 1] <= t) ++j;
    const double local = t - node_time[j];
    const double acceleration = (node_speed[j + 1] - node_speed[j]) / (node_time[j + 1] - node_time[j]);
    const double tau = node_tau[j] + node_speed[j] * local + 0.5 * acceleration * local * local;
    times.tau.push_back(std::clamp(tau, node_tau[j], node_tau[j + 1]));
    times.speed.push_back((node_speed[j] + acceleration * local) * stretch);
  }
  times.tau.push_back(node_tau.back());
  times.speed.push_back(node_speed.back() * stretch);
  return times;
}

std::vector<Control> retimedControls(const System& system, const InputPath& path, const VelocityLayout& layout,
                                     const StepTimes& times) {
  return layout.in_state ? secondOrderControls(system, path, layout, times)
                         : firstOrderControls(system, path, layout, times);
}

}  // namespace bboe
