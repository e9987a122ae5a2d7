#pragma once
// Value types shared by every part of BBoE: states, controls and their bounds.

#include <Eigen/Core>

namespace bboe {

inline constexpr int kMaxStateDim = 8;
inline constexpr int kMaxControlDim = 4;

// Fixed-capacity vectors: no heap allocation on the planners' hot paths.
using State = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1>;
using Control = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxControlDim, 1>;

template <typename Vector>
struct Bounds {
  Vector lower;
  Vector upper;

  bool contains(const Vector& v, double tolerance = 0.0) const {
    return ((v.array() >= lower.array() - tolerance) && (v.array() <= upper.array() + tolerance)).all();
  }
};
using StateBounds = Bounds<State>;
using ControlBounds = Bounds<Control>;

// Where a robot stands: every system's first three state components, (x, y, yaw) for a
// planar system and (x, y, z) for a spatial one (z is 0 for planar and yaw 0 for spatial
// systems). yaw comes before z so that planar poses read {x, y, yaw}.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double z = 0.0;
};

}  // namespace bboe
