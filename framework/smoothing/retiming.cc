#include "framework/smoothing/retiming.h"

#include <algorithm>
#include <cmath>

namespace bboe {

namespace {

// Relative slack when rounding the travel time up to whole steps.
constexpr double kWholeStepSlack = 1e-9;

// A first-order step's control: the run's control at the step's input time, its velocity
// channels scaled by the stretch of input time the step covers over dt.
std::vector<Control> firstOrderControls(const System& system, const InputPath& path, const VelocityLayout& layout,
                                        const StepTimes& times) {
  const ControlBounds& bounds = system.controlBounds();
  const long last = static_cast<long>(path.controls.size()) - 1;
  std::vector<Control> controls;
  controls.reserve(times.tau.size());
  for (std::size_t k = 0; k + 1 < times.tau.size(); ++k) {
    const double a = times.tau[k], b = times.tau[k + 1];
    // The step lies inside one run; its middle names the input step, free of rounding at the ends.
    const long step = std::clamp(static_cast<long>(std::floor(0.5 * (a + b) / path.dt)), 0L, last);
    Control u = path.controls[static_cast<std::size_t>(step)];
    for (const VelocityChannel& ch : layout.channels) u[ch.index] *= (b - a) / path.dt;
    // Scaled in-bound values stay in bounds but for float rounding.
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

StepTimes sampleSteps(const std::vector<double>& node_tau, const std::vector<double>& node_speed, double dt,
                      const std::vector<std::size_t>& runs) {
  const std::size_t nodes = node_tau.size();
  std::vector<double> node_time(nodes, 0.0);
  for (std::size_t j = 0; j + 1 < nodes; ++j) {
    node_time[j + 1] = node_time[j] + 2.0 * (node_tau[j + 1] - node_tau[j]) / (node_speed[j] + node_speed[j + 1]);
  }
  StepTimes times;
  for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
    const std::size_t first = runs[r], end = runs[r + 1];
    const double start = node_time[first];
    const double total = node_time[end] - start;
    const long steps = std::max(1L, static_cast<long>(std::ceil(total / dt * (1.0 - kWholeStepSlack))));
    const double stretch = total / (static_cast<double>(steps) * dt);
    std::size_t j = first;
    for (long k = 0; k < steps; ++k) {
      const double t = start + static_cast<double>(k) * total / static_cast<double>(steps);
      while (j + 1 < end && node_time[j + 1] <= t) ++j;
      const double local = t - node_time[j];
      const double acceleration = (node_speed[j + 1] - node_speed[j]) / (node_time[j + 1] - node_time[j]);
      const double tau = node_tau[j] + node_speed[j] * local + 0.5 * acceleration * local * local;
      times.tau.push_back(k == 0 ? node_tau[first] : std::clamp(tau, node_tau[j], node_tau[j + 1]));
      times.speed.push_back((node_speed[j] + acceleration * local) * stretch);
    }
    if (r + 2 == runs.size()) {
      times.tau.push_back(node_tau[end]);
      times.speed.push_back(node_speed[end] * stretch);
    }
  }
  return times;
}

std::vector<std::size_t> controlRuns(const InputPath& path, const VelocityLayout& layout) {
  const std::size_t steps = path.controls.size();
  std::vector<std::size_t> runs = {0};
  if (!layout.in_state) {
    for (std::size_t j = 1; j < steps; ++j) {
      if (path.controls[j] != path.controls[j - 1]) runs.push_back(j);
    }
  }
  runs.push_back(steps);
  return runs;
}

std::vector<Control> retimedControls(const System& system, const InputPath& path, const VelocityLayout& layout,
                                     const StepTimes& times) {
  return layout.in_state ? secondOrderControls(system, path, layout, times)
                         : firstOrderControls(system, path, layout, times);
}

}  // namespace bboe
