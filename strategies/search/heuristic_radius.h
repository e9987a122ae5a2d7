#pragma once
// r_k of GBRRT / BBoE (paper Alg. 1 line 6): how far around a forward node reverse nodes
// count as its heuristic, shrinking as the reverse tree grows.

#include <algorithm>
#include <cmath>

namespace bboe {

// min(gamma (log|V_rev| / |V_rev|)^(1/(d+1)), delta_hr). With one reverse node the formula
// gives 0 (log 1 = 0), which would leave the goal unusable as a heuristic; delta_hr applies
// then, as in the authors' code.
inline double heuristicRadius(double gamma, double delta_hr, double reverse_nodes, double state_dim) {
  if (reverse_nodes < 2.0) return delta_hr;
  return std::min(gamma * std::pow(std::log(reverse_nodes) / reverse_nodes, 1.0 / (state_dim + 1.0)), delta_hr);
}

}  // namespace bboe
