#pragma once
// How a tree grows toward a target: from a bundle of edges (BBoE, BoE) or by Monte-Carlo
// propagation of random controls (GBRRT, RRT). The search algorithms only see this.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/random.h"
#include "framework/planning/param_set.h"
#include "framework/planning/termination.h"
#include "framework/planning/planner.h"
#include "strategies/expansion.h"

namespace bboe {

// Why the search asks for an expansion; extenders map roles to their strategies.
enum class ExtendRole {
  kExplore,  // toward a random sample (Alg. 1 lines 9 and 27)
  kExploit,  // toward the best reverse-tree node, or the goal (line 23)
  kRandom,   // a random expansion, the target only a hint (lines 29-31)
};

inline constexpr int kNotATreeNode = -1;

class Extender {
 public:
  virtual ~Extender() = default;
  // nullopt when every motion tried was invalid (the paper's NULL). `node_index` is the
  // node's index in the tree of `direction` (kNotATreeNode for a state outside the trees):
  // extenders that remember per node what they tried key it so.
  virtual std::optional<Expansion> extend(const State& node, int node_index, const State& target, TreeDirection direction,
                                          ExtendRole role, Rng& rng, PlannerStatistics& stats) = 0;
  // Every valid motion from `node` (a full expansion, as BoE's best-first search makes), in
  // edge order, into `out`. Only extenders with a finite set of motions offer it.
  virtual bool expandsFully() const { return false; }
  virtual void extendAll(const State& /*node*/, TreeDirection /*direction*/, PlannerStatistics& /*stats*/,
                         std::vector<Expansion>& /*out*/) {}

  // The budget's end. Searches check their termination between iterations; an extender whose
  // one expansion can take milliseconds (BoE's: every near edge) also stops at it.
  void setDeadline(Termination::Clock::time_point deadline) { deadline_ = deadline; }

 protected:
  bool pastDeadline() const { return Termination::Clock::now() >= deadline_; }

 private:
  Termination::Clock::time_point deadline_ = Termination::Clock::time_point::max();
};

// Owns the extender's declared options; makes one extender per solve.
// Throws InputError(source, "theta") when the user set theta for a system whose state is all pose
// (diff_drive): there are no non-pose components for its near radius to bound.
void refuseThetaWithoutNonPose(const System& system, const ParamSet& params);

class ExtenderFactory {
 public:
  virtual ~ExtenderFactory() = default;
  virtual void declareParams(ParamSet& params) = 0;
  // Parameters only a search with a reverse tree and a random step reads: the bidirectional
  // search declares them beside declareParams', so no other planner lists them.
  virtual void declareBidirectionalParams(ParamSet& /*params*/) {}
  // Planner::checkParams for the parameters it declared.
  virtual void checkParams(const System& /*system*/, const ParamSet& /*params*/) const {}
  // Planner::setup: work that reads only the problem's bundle and system.
  virtual void prepare(const PlanningProblem&) const {}
  virtual std::unique_ptr<Extender> make(const PlanningProblem& problem) const = 0;
};

}  // namespace bboe
