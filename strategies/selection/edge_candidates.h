#pragma once
// The near edges of one expansion (beta_near), as an edge-selection strategy sees them:
// ranked by how close each edge ends to the target (beta_near_sorted, ranked lazily by the
// implementation), or in storage order for random picks.

#include <cstdint>
#include <optional>
#include <span>

#include "strategies/expansion.h"

namespace bboe {

struct Candidate {
  std::uint32_t edge = 0;
  double squared_distance = 0.0;  // weighted, from the placed end (start, backward) to the target
};

class EdgeCandidates {
 public:
  virtual ~EdgeCandidates() = default;
  virtual int size() const = 0;
  // The candidate of rank k (0: ends closest to the target), 0 <= k < size(). `stride` > 0
  // says ranks k + stride, k + 2 stride, ... may be asked next, so that the ranking can find
  // them in the same pass.
  virtual Candidate ranked(int k, int stride = 0) = 0;
  // The i-th near edge in no particular order, 0 <= i < size().
  virtual Candidate at(int i) const = 0;
  // beta_biased's skip ranks read from a rank table, best first, when the extender has one for
  // this expansion; empty otherwise (then: ranked()).
  virtual std::span<const std::uint32_t> tableRanks() { return {}; }
  // Propagates the edge (with collision checks); nullopt when its motion is invalid.
  virtual std::optional<Expansion> tryEdge(std::uint32_t edge) = 0;
};

}  // namespace bboe
