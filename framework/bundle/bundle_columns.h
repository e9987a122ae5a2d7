#pragma once
// The raw contents of a bundle of edges, column by column, exactly as stored in a bundle file.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bboe {

// What a bundle was made for; a bundle is only used with a system that matches all of it.
struct BundleIdentity {
  std::string system_name;
  std::uint64_t parameter_hash = 0;
  double dt = 0.0;
  int state_dim = 0;
  int control_dim = 0;
};

// Number of leading state components that form the pose (x, y, yaw); zero at every edge start.
inline constexpr int kPoseDim = 3;

// Every per-edge array of n edges. Doubles are structure-of-arrays (component c of edge i at
// [c * n + i]) so the distance loops run over contiguous memory. Trajectories are float and in
// the edge's local frame (start pose at the origin): collision checks only, never tree states.
struct BundleColumns {
  std::size_t edge_count = 0;
  std::vector<double> start_free;  // components kPoseDim.. of the start (its pose is zero)
  std::vector<double> end;         // every component of the end state
  std::vector<double> control;
  std::vector<std::uint32_t> steps;  // duration in whole integration steps
  // Edge after edge, the state after each step 1..steps[i], state_dim floats per step.
  std::vector<float> trajectory;
};

}  // namespace bboe
