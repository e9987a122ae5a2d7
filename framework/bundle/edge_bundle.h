#pragma once
// A bundle of precomputed edges (paper Sec. III-A): each edge starts at pose 0 with some
// non-pose state, applies one control for a whole number of steps and ends somewhere. The
// planners place edges at tree states (forward) or so that they end at one (backward).
//
// Immutable after construction and shared by every thread; queries use a caller-owned
// BundleQueryWorkspace (bundle_query.h).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "framework/bundle/bundle_columns.h"
#include "framework/bundle/non_pose_index.h"
#include "framework/bundle/pose_rank_index.h"
#include "framework/core/types.h"
#include "systems/system.h"

namespace bboe {

class EdgeBundle {
 public:
  // Checks that `columns` is consistent and was made for `system` (InputError otherwise, naming
  // `source`), then builds the derived columns and the KD-trees over the non-pose coordinates.
  EdgeBundle(const System& system, BundleColumns columns, const std::string& source = "<bundle>");
  EdgeBundle(EdgeBundle&&) noexcept;
  EdgeBundle& operator=(EdgeBundle&&) noexcept;
  ~EdgeBundle();

  const BundleIdentity& identity() const { return identity_; }
  const BundleColumns& columns() const { return columns_; }
  std::size_t size() const { return columns_.edge_count; }
  int stateDim() const { return identity_.state_dim; }
  int controlDim() const { return identity_.control_dim; }
  int nonPoseDim() const { return non_pose_dim_; }

  // Edge i's exact (double) data, in its local frame.
  State startState(std::size_t i) const;
  State endState(std::size_t i) const;
  Control control(std::size_t i) const;
  int steps(std::size_t i) const { return static_cast<int>(columns_.steps[i]); }
  // steps(i) * stateDim() floats: the local state after each step, for collision checks only.
  std::span<const float> trajectory(std::size_t i) const;

  // Component c of every edge's end state (forward ranking), and of every edge's start state
  // expressed in the frame of its end pose (backward ranking), n contiguous doubles each.
  const double* endColumn(int c) const { return columns_.end.data() + static_cast<std::size_t>(c) * size(); }
  const double* startInEndFrameColumn(int c) const {
    return start_in_end_frame_.data() + static_cast<std::size_t>(c) * size();
  }

  // KD-trees over the non-pose coordinates of the starts and of the ends; null when
  // nonPoseDim() == 0 (then every edge is near every state).
  const NonPosePointIndex* startIndex() const { return start_index_.get(); }
  const NonPosePointIndex* endIndex() const { return end_index_.get(); }
  // KD-trees answering rank 0 over every edge's end (forward) or start in its end frame
  // (backward); built when the state is a pose only, null otherwise.
  const PoseRankIndex* forwardRankIndex() const { return forward_rank_index_.get(); }
  const PoseRankIndex* backwardRankIndex() const { return backward_rank_index_.get(); }

  // The largest |x| or |y| of any stored trajectory state: bounds the float rounding error.
  double maxTrajectoryPositionMagnitude() const { return max_position_magnitude_; }
  int minSteps() const { return min_steps_; }
  int maxSteps() const { return max_steps_; }

  // Bytes held by this bundle (stored columns, derived columns and indexes).
  std::size_t memoryBytes() const;

 private:
  BundleIdentity identity_;
  BundleColumns columns_;
  int non_pose_dim_ = 0;
  std::vector<std::uint64_t> trajectory_offset_;  // first float of edge i; n + 1 entries
  std::vector<double> start_in_end_frame_;
  std::unique_ptr<NonPosePointIndex> start_index_;
  std::unique_ptr<NonPosePointIndex> end_index_;
  std::unique_ptr<PoseRankIndex> forward_rank_index_;
  std::unique_ptr<PoseRankIndex> backward_rank_index_;
  double max_position_magnitude_ = 0.0;
  int min_steps_ = 0;
  int max_steps_ = 0;
};

// The identity a bundle for `system` must carry.
BundleIdentity bundleIdentityOf(const System& system);

}  // namespace bboe
