#pragma once
// What the unidirectional and bidirectional searches share: the extender, the random
// source, and turning a tree node into a result. Directionality plugs in by name.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/named_registry.h"
#include "framework/planning/planner.h"
#include "strategies/extender.h"
#include "strategies/search/search_tree.h"

namespace bboe {

class TreeSearch : public Planner {
 public:
  TreeSearch(std::string name, std::unique_ptr<ExtenderFactory> extender);
  std::string name() const override { return name_; }
  void setup(const PlanningProblem& problem) final { extender_->prepare(problem); }
  void checkParams(const System& system) const final { extender_->checkParams(system, params_); }
  PlanResult solve(const PlanningProblem& problem, const Termination& termination) final;

 protected:
  struct Run {
    const Scenario& scenario;
    const System& system;
    Extender& extender;
    Rng rng;
    const Termination& termination;
    PlannerStatistics& stats;
    PlanResult& result;
    bool sketch_trees;  // PlanningProblem::sketch_trees
  };
  // For the bidirectional search's constructor: the extender's reverse-tree and random-step parameters.
  void declareBidirectionalParams() { extender_->declareBidirectionalParams(params_); }
  // Grows the trees until solved or terminated; records the solution with finish().
  virtual void search(Run& run) = 0;
  // Fills the result's solution from the forward tree's node `goal_node`.
  void finish(Run& run, const SearchTree& forward, int goal_node) const;
  // Fills the result's solution with a path assembled otherwise (the connecting search's).
  static void finishWith(Run& run, std::vector<Segment> segments, double cost);
  // Every search calls it once its loop ends: the trees' sizes, the planning time
  // (solution.time_s), then the trees' sketches when asked. The time is taken before the
  // sketches, which can take milliseconds for BoE's trees: the pictures are output, not planning.
  static void endSearch(Run& run, const SearchTree& forward, const SearchTree* reverse = nullptr);

 private:
  std::string name_;
  std::unique_ptr<ExtenderFactory> extender_;
};

struct DirectionalityEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Planner>(std::string planner_name, std::unique_ptr<ExtenderFactory>)> make;
};

DirectionalityEntry unidirectionalEntry();
DirectionalityEntry bidirectionalEntry();
DirectionalityEntry connectEntry();
// The process's directionalities: the built-ins, then any registered since.
NamedRegistry<DirectionalityEntry>& directionalityRegistry();
// Throws InputError("directionality", name, ...) when unknown.
const DirectionalityEntry& directionality(const std::string& name);

}  // namespace bboe
