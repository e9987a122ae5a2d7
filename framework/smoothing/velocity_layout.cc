#include "framework/smoothing/velocity_layout.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "framework/core/input_error.h"

namespace bboe {

namespace {

VelocityChannel channel(std::string name, int index, const double lower, const double upper, double max_acc) {
  return {std::move(name), index, lower, upper, max_acc};
}

int stepCount(const Segment& segment, double dt) { return static_cast<int>(std::lround(segment.duration / dt)); }

}  // namespace

VelocityLayout velocityLayout(const System& system) {
  const SystemDescription& d = system.description();
  const ControlBounds& u = system.controlBounds();
  const StateBounds& x = system.stateBounds();
  VelocityLayout layout;
  if (system.name() == "diff_drive" || system.name() == "unicycle1_v0" || system.name() == "official_unicycle") {
    layout.channels = {channel("v", 0, u.lower[0], u.upper[0], d.max_acceleration),
                       channel("w", 1, u.lower[1], u.upper[1], d.max_angular_acceleration)};
  } else if (system.name() == "car_with_trailer" || system.name() == "car1_v0") {
    layout.channels = {channel("v", 0, u.lower[0], u.upper[0], d.max_acceleration)};
  } else if (system.name() == "unicycle" || system.name() == "unicycle2_v0") {
    layout.in_state = true;
    layout.channels = {channel("v", 3, x.lower[3], x.upper[3], d.max_acceleration),
                       channel("w", 4, x.lower[4], x.upper[4], d.max_angular_acceleration)};
  } else {
    throw InputError(system.name(), "system", "the smoother knows diff_drive, official_unicycle, unicycle and car_with_trailer only");
  }
  return layout;
}

std::vector<std::vector<double>> velocityHistory(const System& system, const VelocityLayout& layout,
                                                 const Solution& solution) {
  const std::size_t channels = layout.channels.size();
  std::vector<std::vector<double>> history;
  auto pick = [&](const auto& vector) {
    std::vector<double> row(channels);
    for (std::size_t c = 0; c < channels; ++c) row[c] = vector[layout.channels[c].index];
    return row;
  };
  if (layout.in_state) {
    State x = solution.start;
    history.push_back(pick(x));
    for (const Segment& s : solution.segments) {
      for (int k = 0; k < stepCount(s, solution.dt); ++k) {
        x = system.step(x, s.control);
        history.push_back(pick(x));
      }
    }
    return history;
  }
  history.emplace_back(channels, 0.0);
  for (const Segment& s : solution.segments) history.insert(history.end(), stepCount(s, solution.dt), pick(s.control));
  history.emplace_back(channels, 0.0);
  return history;
}

std::vector<double> peakAccelerations(const System& system, const VelocityLayout& layout, const Solution& solution) {
  const std::vector<std::vector<double>> history = velocityHistory(system, layout, solution);
  std::vector<double> peak(layout.channels.size(), 0.0);
  for (std::size_t k = 1; k < history.size(); ++k) {
    for (std::size_t c = 0; c < peak.size(); ++c) {
      peak[c] = std::max(peak[c], std::abs(history[k][c] - history[k - 1][c]) / solution.dt);
    }
  }
  return peak;
}

}  // namespace bboe
