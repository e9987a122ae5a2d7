#include "best_few.h"

#include <algorithm>
#include <memory>
#include <optional>

#include "strategies/bundle_extender.h"
#include "strategies/monte_carlo_extender.h"
#include "strategies/registries.h"

namespace best_few {
namespace {

using namespace bboe;

// The `width` best-ranked near edges, best first; the first valid one is the expansion.
class BestFew final : public EdgeSelection {
 public:
  explicit BestFew(int width) : width_(width) {}
  std::optional<Expansion> select(EdgeCandidates& candidates, Rng&) const override {
    for (int rank = 0; rank < std::min(width_, candidates.size()); ++rank) {
      if (auto expansion = candidates.tryEdge(candidates.ranked(rank).edge)) return expansion;
    }
    return std::nullopt;
  }

 private:
  int width_;
};

// The primary extender's expansion, or the fallback's when it found none.
class Fallback final : public Extender {
 public:
  Fallback(std::unique_ptr<Extender> primary, std::unique_ptr<Extender> fallback)
      : primary_(std::move(primary)), fallback_(std::move(fallback)) {}
  std::optional<Expansion> extend(const State& node, int node_index, const State& target, TreeDirection direction,
                                  ExtendRole role, Rng& rng, PlannerStatistics& stats) override {
    if (auto expansion = primary_->extend(node, node_index, target, direction, role, rng, stats)) return expansion;
    return fallback_->extend(node, node_index, target, direction, role, rng, stats);
  }

 private:
  std::unique_ptr<Extender> primary_, fallback_;
};

class FallbackFactory final : public ExtenderFactory {
 public:
  FallbackFactory(std::unique_ptr<ExtenderFactory> primary, std::unique_ptr<ExtenderFactory> fallback)
      : primary_(std::move(primary)), fallback_(std::move(fallback)) {}
  // The planner's parameters are the primary's; the fallback keeps its defaults (both declare
  // theta, and one name is one parameter).
  void declareParams(ParamSet& params) override {
    primary_->declareParams(params);
    fallback_->declareParams(fallback_params_);
  }
  void declareBidirectionalParams(ParamSet& params) override {
    primary_->declareBidirectionalParams(params);
    fallback_->declareBidirectionalParams(fallback_params_);
  }
  void checkParams(const System& system, const ParamSet& params) const override { primary_->checkParams(system, params); }
  void prepare(const PlanningProblem& problem) const override {
    primary_->prepare(problem);
    fallback_->prepare(problem);
  }
  std::unique_ptr<Extender> make(const PlanningProblem& problem) const override {
    return std::make_unique<Fallback>(primary_->make(problem), fallback_->make(problem));
  }

 private:
  std::unique_ptr<ExtenderFactory> primary_, fallback_;
  ParamSet fallback_params_;
};

}  // namespace

void registerBestFew() {
  edgeSelectionRegistry().add({"best_few", "the `width` best-ranked near edges, best first",
                               {{"width", 8, 1, 100000, true, "best-ranked near edges tried"}},
                               [](const SelectionOptions& o) { return std::make_unique<BestFew>(o.integer("width")); }});
  const BundleRoles roles{.explore = "best_few", .exploit = "best_few", .exploit_alternative = "random", .random = "random_single"};
  plannerRegistry().add({"bboe_best_few", "BBoE's search with best_few, falling back to Monte-Carlo propagation", [roles] {
                           return directionality("bidirectional")
                               .make("bboe_best_few", std::make_unique<FallbackFactory>(makeBundleExtenderFactory(roles),
                                                                                        makeMonteCarloExtenderFactory()));
                         }});
}

}  // namespace best_few
