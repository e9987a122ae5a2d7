#pragma once
// A time-optimal speed profile along a path under velocity and acceleration limits.
// The path parameter tau is the input solution's own time; the profile chooses the speed
// s = dtau/dt at nodes along it, so the robot's velocity there is rate * s.

#include <string>
#include <vector>

namespace bboe {

struct SpeedProblem {
  std::vector<double> tau;                     // node positions, strictly increasing
  // Per node and velocity channel: the path's velocity per unit speed arriving at the node
  // and leaving it (they differ where the input's control jumps; at rest before the start
  // and after the end).
  std::vector<std::vector<double>> rate_in;
  std::vector<std::vector<double>> rate_out;
  std::vector<double> max_speed;               // per node, from the velocity bounds
  std::vector<double> max_acceleration;        // per channel
  double dt = 0.1;                             // a velocity jump at a node is taken within one step
};

struct SpeedProfile {
  std::vector<double> speed;  // per node
  bool converged = false;
  std::string message;        // Ceres' one-line summary
  double solve_time_s = 0.0;
};

// Minimises travel time with Ceres: speeds are bounded parameters (velocity limits and, where
// the rate jumps, the one-step jump allowance), acceleration limits scaled by `margin` are
// hinge penalties. Single-threaded, so the same problem always gives the same profile.
SpeedProfile solveSpeedProfile(const SpeedProblem& problem, double margin);

}  // namespace bboe
