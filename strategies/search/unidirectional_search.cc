// A goal-biased forward tree: with probability goal_bias it extends the nearest node toward
// the goal (an exploitation expansion), otherwise toward a uniform random state. With
// min_spacing > 0 (Db-RRT's delta, Alg. 2 line 14) a new state that is not in the goal region
// joins the tree only when no node lies within min_spacing of it.
#include "strategies/search/goal_along_motion.h"
#include "strategies/search/state_sampler.h"
#include "strategies/search/tree_search.h"

namespace bboe {
namespace {

class UnidirectionalSearch final : public TreeSearch {
 public:
  UnidirectionalSearch(std::string name, std::unique_ptr<ExtenderFactory> extender)
      : TreeSearch(std::move(name), std::move(extender)) {
    params_.declare("goal_bias", &goal_bias_, 0.0, 1.0, "probability of extending toward the goal (OMPL's default 0.05)");
    params_.declare("min_spacing", &min_spacing_, 0.0, 1e6,
                    "a new state joins the tree only farther than this (System::distance) from every node; 0: always");
    declareSampling(params_, &sampling_);
    declareGoalStepsWithin(params_, &goal_steps_within_);
  }

 private:
  void search(Run& run) override {
    SearchTree forward(run.system, run.scenario.start);
    const StateSampler sample(run.system, run.scenario.world, sampling_);
    for (std::uint64_t k = 1; !run.termination.shouldStop(k - 1); ++k) {
      run.stats.iterations = k;
      const bool toward_goal = run.rng.uniform01() < goal_bias_;
      const State target = toward_goal ? run.scenario.goal.goal : sample(run.rng);
      int parent;
      {
        PhaseTimer t(run.stats.phases.nearest_neighbour_s);
        parent = forward.nearest(target);
      }
      auto e = run.extender.extend(forward.node(parent).state, parent, target, TreeDirection::kForward,
                                         toward_goal ? ExtendRole::kExploit : ExtendRole::kExplore, run.rng, run.stats);
      if (!e) continue;
      const bool reaches_goal = reachesGoalAlong(run.system, run.scenario.goal, goal_steps_within_, forward.node(parent).state, *e);
      if (!reaches_goal && min_spacing_ > 0.0 &&
          run.system.distance(forward.node(forward.nearest(e->new_state)).state, e->new_state) <= min_spacing_) {
        continue;
      }
      const int added = forward.add(parent, *e);
      if (reaches_goal) {
        finish(run, forward, added);
        break;
      }
    }
    endSearch(run, forward);
  }

  double goal_bias_ = 0.05;
  double min_spacing_ = 0.0;
  std::string sampling_ = "uniform";
  double goal_steps_within_ = 0.0;
};

}  // namespace

DirectionalityEntry unidirectionalEntry() {
  return {"unidirectional", "one goal-biased forward tree",
          [](std::string name, std::unique_ptr<ExtenderFactory> extender) -> std::unique_ptr<Planner> {
            return std::make_unique<UnidirectionalSearch>(std::move(name), std::move(extender));
          }};
}

}  // namespace bboe
