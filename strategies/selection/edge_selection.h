#pragma once
// Edge-selection strategies (paper Sec. III-B): which near edges to try, in which order.
// A new strategy is one file in strategies/selection/ and one line in edge_selection_registry.cc.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/random.h"
#include "strategies/selection/edge_candidates.h"

namespace bboe {

struct SelectionOptions {
  int skip_n = 500;       // N of beta_biased
  int ranks_m = 0;        // M fixed (skip |near| / M); 0: M = |near| / N
  int best_of_k = 100;    // K of best_of_k
};

class EdgeSelection {
 public:
  virtual ~EdgeSelection() = default;
  virtual std::optional<Expansion> select(EdgeCandidates& candidates, Rng& rng) const = 0;
  // Whether the extender should build rank tables for it at setup (rank_table_skip_n).
  virtual bool wantsRankTable() const { return false; }
};

struct EdgeSelectionEntry {
  std::string name;
  std::string summary;
  // The SelectionOptions it reads, by parameter name ("N", "M", "K"): a planner declares only
  // the parameters of the strategies it uses.
  std::vector<std::string> reads;
  std::function<std::unique_ptr<EdgeSelection>(const SelectionOptions&)> make;
};

// Each strategy file defines one of these.
EdgeSelectionEntry biasedSkipNEntry();
EdgeSelectionEntry randomEdgesEntry();
EdgeSelectionEntry bestOfKEntry();
EdgeSelectionEntry bestOfMEntry();
EdgeSelectionEntry fullBoeEntry();
EdgeSelectionEntry randomSingleEntry();
EdgeSelectionEntry rankTableSkipNEntry();

const std::vector<EdgeSelectionEntry>& edgeSelections();
// Throws InputError("strategy", name, ...) when unknown.
const EdgeSelectionEntry& edgeSelection(const std::string& name);
std::unique_ptr<EdgeSelection> makeEdgeSelection(const std::string& name, const SelectionOptions& options);

// M = |beta_near| / N, at least 1: the size of beta_random and (with the best edge) of beta_biased.
inline int skipMultiple(int near_count, int skip_n) { return near_count / skip_n > 0 ? near_count / skip_n : 1; }
// M and the skip between ranks of beta_biased: the paper's M = |near| / N, or a fixed M with
// skip |near| / M (at least 1).
inline int ranksM(int near_count, const SelectionOptions& o) { return o.ranks_m > 0 ? o.ranks_m : skipMultiple(near_count, o.skip_n); }
inline int rankSkip(int near_count, const SelectionOptions& o) { return o.ranks_m > 0 ? skipMultiple(near_count, o.ranks_m) : o.skip_n; }

// Tries the near edges at the given positions (EdgeCandidates::at) and keeps the valid
// expansion that ends closest to the target.
std::optional<Expansion> bestValidOf(EdgeCandidates& candidates, const std::vector<int>& positions);

// Tries the ranks first, first + skip, ... below candidates.size() in order, and returns the
// first valid expansion (the beta_biased loop of Alg. 2).
std::optional<Expansion> firstValidOfRanks(EdgeCandidates& candidates, int first, int skip);

// `count` distinct positions of [0, n) in random order (partial Fisher-Yates).
void sampleDistinct(int n, int count, Rng& rng, std::vector<int>& out);

}  // namespace bboe
