#pragma once
// Where a system's velocities live in a solution and how fast they may change: the smoother
// scales them along the path, the limit checks measure them.

#include <string>
#include <vector>

#include "framework/solution/solution.h"
#include "systems/system.h"

namespace bboe {

struct VelocityChannel {
  std::string name;     // "v" or "w"
  int index = 0;        // a control index (first-order systems) or a state index (second-order)
  double lower = 0.0;   // velocity bounds
  double upper = 0.0;
  double max_acceleration = 0.0;
};

struct VelocityLayout {
  // Second-order systems (the unicycle) carry their velocities in the state and are driven by
  // accelerations; first-order ones (diff_drive, the car) take velocities as controls.
  bool in_state = false;
  // First-order control components that are not velocities (the car's steering angle) are
  // kept as they are: a retimed step scales the velocities only.
  std::vector<VelocityChannel> channels;
};

// Whether the smoother knows where this system's velocities are (SystemEntry::smoothing).
bool hasVelocityLayout(const System& system);
// Throws InputError(system name, "system", ...) for a system without one.
VelocityLayout velocityLayout(const System& system);

// The velocities of every channel along a solution, one row per instant: for first-order
// systems at rest before the first step, each step's control, at rest after the last; for
// second-order ones the state before the first and after every step.
std::vector<std::vector<double>> velocityHistory(const System& system, const VelocityLayout& layout,
                                                 const Solution& solution);

// The largest |velocity change| / dt per channel over the history.
std::vector<double> peakAccelerations(const System& system, const VelocityLayout& layout, const Solution& solution);

}  // namespace bboe
