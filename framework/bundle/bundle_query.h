#pragma once
// The planners' questions to a bundle: which edges fit a state (beta_near, paper Alg. 2 line 1)
// and how close each one, placed there, gets to a desired state (line 2).

#include <cstdint>
#include <vector>

#include "framework/bundle/edge_bundle.h"
#include "framework/bundle/ranked_edges.h"
#include "systems/system.h"

namespace bboe {

// Forward: the edge starts at the tree state (forward tree). Backward: the edge is placed so
// that it ends at the tree state (reverse tree).
enum class EdgeDirection { kForward, kBackward };

// Per-thread scratch memory: after warm-up no query allocates.
struct BundleQueryWorkspace {
  std::vector<std::uint32_t> near;
  IndexMatches index_matches;
  std::vector<double> squared_distances;
  RankedEdges ranked;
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

 private:
  // Squared distances from the frame-local target to the edges in ws.near (or to all edges).
  void squaredDistances(const double* const* columns, const State& local_target, const std::uint32_t* subset,
                        std::size_t count, double* out) const;

  const EdgeBundle* bundle_;
  const System* system_;
  std::vector<bool> is_angle_;  // per state component
};

}  // namespace bboe
