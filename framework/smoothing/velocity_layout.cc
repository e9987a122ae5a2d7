#include "framework/smoothing/velocity_layout.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "framework/core/input_error.h"
#include "systems/system_registry.h"

namespace bboe {

namespace {

int stepCount(const Segment& segment, double dt) { return static_cast<int>(std::lround(segment.duration / dt)); }

}  // namespace

bool hasVelocityLayout(const System& system) {
  const SystemEntry* entry = systemRegistry().find(system.name());
  return entry != nullptr && !entry->smoothing.velocities.empty();
}

VelocityLayout velocityLayout(const System& system) {
  const SystemEntry* entry = systemRegistry().find(system.name());
  if (!hasVelocityLayout(system)) {
    throw InputError(system.name(), "system", "the smoother does not know where this system's velocities are (SystemEntry::smoothing)");
  }
  const SystemDescription& d = system.description();
  VelocityLayout layout;
  layout.in_state = entry->smoothing.in_state;
  for (const VelocityComponent& v : entry->smoothing.velocities) {
    const double lower = layout.in_state ? system.stateBounds().lower[v.index] : system.controlBounds().lower[v.index];
    const double upper = layout.in_state ? system.stateBounds().upper[v.index] : system.controlBounds().upper[v.index];
    layout.channels.push_back({v.name, v.index, lower, upper, v.angular ? d.max_angular_acceleration : d.max_acceleration});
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
