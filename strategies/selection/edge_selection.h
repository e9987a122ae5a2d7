#pragma once
// Edge-selection strategies (paper Sec. III-B): which near edges to try, in which order.
// A new strategy is one file in strategies/selection/ (its class and its entry function, built
// because the folder is globbed) and one registration line in edge_selection_registry.cc; a
// program or a plug-in registers its own with edgeSelectionRegistry().add().

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/named_registry.h"
#include "framework/core/random.h"
#include "strategies/selection/edge_candidates.h"

namespace bboe {

// A parameter a strategy reads, declared by its entry; the planner declares it in its ParamSet
// (so --param, manifests, `bboe list` and results see it). Strategies of one planner that
// declare the same name share one value, so they must declare it alike (N is read by beta_biased
// and beta_random).
struct StrategyParam {
  std::string name;
  double default_value = 0.0;
  double min = 0.0;
  double max = 0.0;
  bool integer = true;
  std::string doc;
  bool operator==(const StrategyParam&) const = default;
};

// The values of a strategy's parameters by name; makeEdgeSelection fills in the defaults of
// those not given.
struct SelectionOptions {
  std::map<std::string, double> values;
  // Throws std::logic_error for a parameter the strategy did not declare.
  double at(const std::string& name) const;
  int integer(const std::string& name) const { return static_cast<int>(at(name)); }
};

// The built-in strategies' parameters.
extern const StrategyParam kSkipN;     // N of beta_biased
extern const StrategyParam kRanksM;    // M fixed (skip |near| / M); 0: M = |near| / N
extern const StrategyParam kBestOfK;   // K of best_of_k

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
  // The parameters it reads: a planner declares only those of the strategies it uses.
  std::vector<StrategyParam> params;
  std::function<std::unique_ptr<EdgeSelection>(const SelectionOptions&)> make;
};

// The process's strategies: the built-ins, then any registered since.
NamedRegistry<EdgeSelectionEntry>& edgeSelectionRegistry();
// Throws InputError("strategy", name, ...) when unknown.
const EdgeSelectionEntry& edgeSelection(const std::string& name);
std::unique_ptr<EdgeSelection> makeEdgeSelection(const std::string& name, const SelectionOptions& options);

// M = |beta_near| / N, at least 1: the size of beta_random and (with the best edge) of beta_biased.
inline int skipMultiple(int near_count, int skip_n) { return near_count / skip_n > 0 ? near_count / skip_n : 1; }
// M and the skip between ranks of beta_biased: the paper's M = |near| / N, or a fixed M with
// skip |near| / M (at least 1).
// They read kSkipN and kRanksM.
int ranksM(int near_count, const SelectionOptions& o);
int rankSkip(int near_count, const SelectionOptions& o);

// Tries the near edges at the given positions (EdgeCandidates::at) and keeps the valid
// expansion that ends closest to the target.
std::optional<Expansion> bestValidOf(EdgeCandidates& candidates, const std::vector<int>& positions);

// Tries the ranks first, first + skip, ... below candidates.size() in order, and returns the
// first valid expansion (the beta_biased loop of Alg. 2).
std::optional<Expansion> firstValidOfRanks(EdgeCandidates& candidates, int first, int skip);

// `count` distinct positions of [0, n) in random order (partial Fisher-Yates).
void sampleDistinct(int n, int count, Rng& rng, std::vector<int>& out);

}  // namespace bboe
