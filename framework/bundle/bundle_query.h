#pragma once
// The planners' questions to a bundle: which edges fit a state (beta_near, paper Alg. 2 line 1)
// and how close each one, placed there, gets to a desired state (line 2).

#include <cstdint>
#include <optional>
#include <vector>

#include "framework/bundle/edge_bundle.h"
#include "framework/bundle/pose_rank_index.h"
#include "framework/bundle/ranked_edges.h"
#include "systems/system.h"

namespace bboe {

// Forward: the edge starts at the tree state (forward tree). Backward: the edge is placed so
// that it ends at the tree state (reverse tree).
enum class EdgeDirection { kForward, kBackward };

// Per-thread scratch memory: after warm-up no query allocates. Also holds the expansion being
// ranked lazily (BundleQuery::beginRanking).
struct BundleQueryWorkspace {
  std::vector<std::uint32_t> near;
  IndexMatches index_matches;
  std::vector<double> squared_distances;
  RankedEdges ranked;
  std::vector<PoseIndexMatch> pose_matches;
  State local_target;
  EdgeDirection direction = EdgeDirection::kForward;
  bool every_edge = false;        // beta_near is the whole bundle (no non-pose coordinates)
  // Edges left out of this ranking (ascending; null: none), e.g. those already tried from the node.
  const std::vector<std::uint32_t>* excluded = nullptr;
  bool distances_ready = false;   // ranked holds every candidate's distance
};

class BundleQuery {
 public:
  // Throws InputError when the bundle was made for another system or other parameters.
  BundleQuery(const EdgeBundle& bundle, const System& system);

  const EdgeBundle& bundle() const { return *bundle_; }
  const System& system() const { return *system_; }

  // Edges whose non-pose coordinates at their start (forward) or end (backward) are closer
  // than theta (Euclidean in System::nonPoseCoordinates) to x's; every edge when the system
  // has no non-pose coordinates. Ascending edge indices, into ws.near.
  void nearEdges(const State& x, double theta, EdgeDirection direction, BundleQueryWorkspace& ws) const;

  // The near edges of x with the weighted squared distance (System::distance squared) from
  // their placed end (forward) or placed start (backward) to `target`, into ws.ranked.
  // The target is moved once into the placement frame; the loops then run over contiguous
  // structure-of-arrays doubles.
  RankedEdges& rankNearEdges(const State& x, const State& target, double theta, EdgeDirection direction,
                             BundleQueryWorkspace& ws) const;

  // The same ranking, computed only as far as it is asked for: beginRanking finds beta_near
  // and moves the target into the placement frame; rank(0) then comes from the bundle's pose
  // index when it has one (exactly the rank 0 of rankNearEdges), and any further rank from
  // one pass over beta_near plus a selection.
  // `excluded` (ascending edge indices, may be null) leaves edges out of beta_near; it must
  // stay unchanged until the ranking is done. `known_near` (may be null) is x's beta_near from an
  // earlier nearEdges with the same theta and direction: a tree node's never changes, so its
  // extender keeps it instead of querying the index again.
  void beginRanking(const State& x, const State& target, double theta, EdgeDirection direction, BundleQueryWorkspace& ws,
                    const std::vector<std::uint32_t>* excluded = nullptr,
                    const std::vector<std::uint32_t>* known_near = nullptr) const;
  std::size_t candidateCount(const BundleQueryWorkspace& ws) const {
    return ws.every_edge ? bundle_->size() - (ws.excluded ? ws.excluded->size() : 0) : ws.near.size();
  }
  // `stride` > 0: ranks k + stride, k + 2 stride, ... may be asked next (RankedEdges::rank).
  RankedCandidate rank(std::size_t k, BundleQueryWorkspace& ws, std::size_t stride = 0) const;
  // The target in the node's frame (angles wrapped), as the ranking sees it.
  const State& localTarget(const BundleQueryWorkspace& ws) const { return ws.local_target; }
  // The i-th candidate in edge order, with its distance.
  RankedCandidate at(std::size_t i, const BundleQueryWorkspace& ws) const;

 private:
  // Squared distances from the frame-local target to the edges in ws.near (or to all edges).
  void squaredDistances(const double* const* columns, const State& local_target, const std::uint32_t* subset,
                        std::size_t count, double* out) const;
  // One edge's distance, bit for bit what squaredDistances computes for it.
  double squaredDistance(std::uint32_t edge, EdgeDirection direction, const State& local_target) const;
  const double* column(EdgeDirection direction, int c) const {
    return direction == EdgeDirection::kForward ? bundle_->endColumn(c) : bundle_->startInEndFrameColumn(c);
  }
  // Rank 0 from the pose index; nullopt when the index cannot prove it (then: a full pass).
  std::optional<RankedCandidate> indexedRankZero(BundleQueryWorkspace& ws) const;
  void computeAllDistances(BundleQueryWorkspace& ws) const;

  const EdgeBundle* bundle_;
  const System* system_;
  std::vector<bool> is_angle_;  // per state component
};

}  // namespace bboe
