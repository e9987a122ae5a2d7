#pragma once
// Expansion with a bundle of edges (paper Alg. 2 and 3): the near edges of the node, ranked by
// how close they end to the target, handed to the edge-selection strategy of the role.

#include <map>
#include <memory>
#include <string>

#include "framework/core/random.h"
#include "strategies/extender.h"

namespace bboe {

// The edge-selection strategy (by registry name) used for each role.
struct BundleRoles {
  std::string explore;              // Alg. 1 lines 9 and 27 (k_bias forced to 1)
  std::string exploit;              // line 23, with probability k_bias
  std::string exploit_alternative;  // line 23, with probability 1 - k_bias
  std::string random;               // lines 29-31 (Alg. 3)
  std::string reverse = "";         // every reverse-tree expansion, when set (else by role as forward)
};

struct BundleExtenderOptions {
  double k_bias = 0.85;
  // The roles' strategies' own parameters (StrategyParam), by name: N, M, K, a plug-in's.
  std::map<std::string, int> strategy_integers;
  std::map<std::string, double> strategy_reals;
  double theta = 0.1;  // beta_near radius over the non-pose coordinates
  bool skip_tried = false;  // exclude edges already tried from the node
  // How a reverse-tree edge reaches the node: "placed" (the stored edge placed so that it ends
  // there, starting at its own start state) or "integrated" (its control integrated backward
  // in time from the node, as the official code's reverse tree does).
  std::string reverse_propagation = "placed";
};

// Alg. 2 lines 5-7: one draw; true (beta_biased) with probability k_bias.
inline bool drawBiased(double k_bias, Rng& rng) { return rng.uniform01() < k_bias; }

std::unique_ptr<ExtenderFactory> makeBundleExtenderFactory(BundleRoles roles);

}  // namespace bboe
