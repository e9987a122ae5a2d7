#include "framework/bundle/edge_bundle.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "framework/core/input_error.h"

namespace bboe {
namespace {

void requireSize(std::size_t actual, std::size_t expected, const std::string& source, const char* field) {
  if (actual != expected) {
    throw InputError(source, field,
                     "holds " + std::to_string(actual) + " values, expected " + std::to_string(expected));
  }
}

template <typename T>
std::size_t bytesOf(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

BundleIdentity bundleIdentityOf(const System& system) {
  return {system.name(), system.parameterHash(), system.dt(), system.stateDim(), system.controlDim()};
}

EdgeBundle::EdgeBundle(const System& system, BundleColumns columns, const std::string& source)
    : identity_(bundleIdentityOf(system)), columns_(std::move(columns)), non_pose_dim_(system.nonPoseDim()) {
  const std::size_t n = columns_.edge_count;
  const auto sd = static_cast<std::size_t>(identity_.state_dim);
  requireSize(columns_.start_free.size(), (sd - kPoseDim) * n, source, "start_free");
  requireSize(columns_.end.size(), sd * n, source, "end");
  requireSize(columns_.control.size(), static_cast<std::size_t>(identity_.control_dim) * n, source, "control");
  requireSize(columns_.steps.size(), n, source, "steps");

  trajectory_offset_.resize(n + 1);
  trajectory_offset_[0] = 0;
  min_steps_ = n == 0 ? 0 : static_cast<int>(columns_.steps[0]);
  for (std::size_t i = 0; i < n; ++i) {
    if (columns_.steps[i] == 0) throw InputError(source, "steps", "edge " + std::to_string(i) + " has no step");
    trajectory_offset_[i + 1] = trajectory_offset_[i] + columns_.steps[i] * sd;
    min_steps_ = std::min(min_steps_, static_cast<int>(columns_.steps[i]));
    max_steps_ = std::max(max_steps_, static_cast<int>(columns_.steps[i]));
  }
  requireSize(columns_.trajectory.size(), trajectory_offset_[n], source, "trajectory");
  for (std::size_t f = 0; f < columns_.trajectory.size(); f += sd) {
    max_position_magnitude_ = std::max({max_position_magnitude_, std::abs(static_cast<double>(columns_.trajectory[f])),
                                        std::abs(static_cast<double>(columns_.trajectory[f + 1]))});
    if (system.spatial()) max_position_magnitude_ = std::max(max_position_magnitude_, std::abs(static_cast<double>(columns_.trajectory[f + 2])));
  }

  // Backward placement ranks each edge by its start seen from its end pose, so that placing
  // the edge to end at g puts the start at transform(start_in_end_frame, pose of g).
  start_in_end_frame_.resize(sd * n);
  for (std::size_t i = 0; i < n; ++i) {
    const State local = system.inverseTransform(startState(i), system.poseOf(endState(i)));
    for (std::size_t c = 0; c < sd; ++c) start_in_end_frame_[c * n + i] = local[static_cast<Eigen::Index>(c)];
  }

  if (non_pose_dim_ > 0) {
    const auto k = static_cast<std::size_t>(non_pose_dim_);
    std::vector<double> starts(k * n);
    std::vector<double> ends(k * n);
    for (std::size_t i = 0; i < n; ++i) {
      system.nonPoseCoordinates(startState(i), starts.data() + i * k);
      system.nonPoseCoordinates(endState(i), ends.data() + i * k);
    }
    start_index_ = std::make_unique<NonPosePointIndex>(non_pose_dim_, std::move(starts));
    end_index_ = std::make_unique<NonPosePointIndex>(non_pose_dim_, std::move(ends));
  } else if (sd == static_cast<std::size_t>(kPoseDim) && !system.spatial()) {
    const double* weights = system.distanceWeights().data();
    const double* ends[3] = {endColumn(0), endColumn(1), endColumn(2)};
    const double* starts[3] = {startInEndFrameColumn(0), startInEndFrameColumn(1), startInEndFrameColumn(2)};
    forward_rank_index_ = std::make_unique<PoseRankIndex>(ends, n, weights);
    backward_rank_index_ = std::make_unique<PoseRankIndex>(starts, n, weights);
  }
}

EdgeBundle::EdgeBundle(EdgeBundle&&) noexcept = default;
EdgeBundle& EdgeBundle::operator=(EdgeBundle&&) noexcept = default;
EdgeBundle::~EdgeBundle() = default;

State EdgeBundle::startState(std::size_t i) const {
  const std::size_t n = size();
  State s = State::Zero(stateDim());
  for (int c = kPoseDim; c < stateDim(); ++c) s[c] = columns_.start_free[(c - kPoseDim) * n + i];
  return s;
}

State EdgeBundle::endState(std::size_t i) const {
  const std::size_t n = size();
  State s(stateDim());
  for (int c = 0; c < stateDim(); ++c) s[c] = columns_.end[c * n + i];
  return s;
}

Control EdgeBundle::control(std::size_t i) const {
  const std::size_t n = size();
  Control u(controlDim());
  for (int c = 0; c < controlDim(); ++c) u[c] = columns_.control[c * n + i];
  return u;
}

std::span<const float> EdgeBundle::trajectory(std::size_t i) const {
  return {columns_.trajectory.data() + trajectory_offset_[i], trajectory_offset_[i + 1] - trajectory_offset_[i]};
}

std::size_t EdgeBundle::memoryBytes() const {
  std::size_t bytes = bytesOf(columns_.start_free) + bytesOf(columns_.end) + bytesOf(columns_.control) +
                      bytesOf(columns_.steps) + bytesOf(columns_.trajectory) + bytesOf(trajectory_offset_) +
                      bytesOf(start_in_end_frame_);
  // Points plus the tree's index permutation and roughly one node per 8 points (leaf size 16).
  for (const auto* index : {start_index_.get(), end_index_.get()}) {
    if (index) bytes += index->size() * (index->dim() * sizeof(double) + sizeof(std::uint32_t) + 8);
  }
  for (const auto* index : {forward_rank_index_.get(), backward_rank_index_.get()}) {
    if (index) bytes += index->memoryBytes();
  }
  return bytes;
}

}  // namespace bboe
