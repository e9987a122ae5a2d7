// The official BBoE code's choices, offered as options (issue 26): free targets at rest, the
// goal tested along a motion, one propagation in GBRRT's random step, untried-edge draws, and
// reverse edges integrated backward.
// Each is off by default; each test shows the option doing what it says, and the default not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "framework/scenario/scenario.h"
#include "strategies/bundle_extender.h"
#include "strategies/monte_carlo_extender.h"
#include "strategies/search/goal_along_motion.h"
#include "strategies/search/state_sampler.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

Scenario shipped(const std::string& name) {
  return loadScenario(BBOE_SOURCE_DIR "/experiments/scenarios/" + name + ".yaml", systemRegistry());
}

TEST(Sampling, FreeAtRestDrawsFreePositionsWithEveryOtherComponentZero) {
  const Scenario scenario = shipped("official/treaded");
  const StateSampler free_at_rest(*scenario.system, scenario.world, "free_at_rest");
  const StateSampler uniform(*scenario.system, scenario.world, "uniform");
  Rng rng(5);
  int uniform_in_obstacles = 0;
  int uniform_moving = 0;
  for (int i = 0; i < 2000; ++i) {
    const State x = free_at_rest(rng);
    ASSERT_TRUE(scenario.world.isFreePoint({x[0], x[1]})) << i;
    for (int c = 2; c < x.size(); ++c) ASSERT_EQ(x[c], 0.0) << i;
    const State y = uniform(rng);
    uniform_in_obstacles += scenario.world.isFreePoint({y[0], y[1]}) ? 0 : 1;
    uniform_moving += y[3] != 0.0 ? 1 : 0;
  }
  // The default is what it says too: about a fifth of this world is (buffered) obstacle.
  EXPECT_GT(uniform_in_obstacles, 100);
  EXPECT_EQ(uniform_moving, 2000);
}

// The quadrotor's targets (get_random_point): a free 3-D position, z drawn from the world's
// height, and velocities uniform in their bounds; uniform sampling lands in the walls.
TEST(Sampling, FreeDrawsFreeSpatialPositionsWithUniformVelocities) {
  const Scenario scenario = shipped("official/quadrotor_narrow");
  const StateSampler free(*scenario.system, scenario.world, "free");
  const StateSampler uniform(*scenario.system, scenario.world, "uniform");
  const Box3& bounds = scenario.world.spatialBounds();
  Rng rng(8);
  int uniform_in_walls = 0;
  double lowest = 1e9, highest = -1e9, fastest = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const State x = free(rng);
    ASSERT_TRUE(scenario.world.isFreeSpatialPoint({x[0], x[1], x[2]})) << i;
    lowest = std::min(lowest, x[2]);
    highest = std::max(highest, x[2]);
    for (int c = 3; c < 6; ++c) {
      ASSERT_LE(std::abs(x[c]), 0.5) << i;
      fastest = std::max(fastest, std::abs(x[c]));
    }
    const State y = uniform(rng);
    ASSERT_TRUE(y[2] >= bounds.min_z && y[2] <= bounds.max_z) << i;
    uniform_in_walls += scenario.world.isFreeSpatialPoint({y[0], y[1], y[2]}) ? 0 : 1;
  }
  EXPECT_LT(lowest, bounds.min_z + 0.5);
  EXPECT_GT(highest, bounds.max_z - 0.5);
  EXPECT_GT(fastest, 0.49);
  // The two walls, with their buffers, fill about a tenth of the box.
  EXPECT_GT(uniform_in_walls, 100);
}

// diff_drive at constant speed along x through a goal disc of radius 0.5 around (5, 0): the
// motion ends at x = 10, 5 m past the goal.
struct StraightThroughTheGoal {
  std::shared_ptr<const System> system = systemRegistry().makeDefault("diff_drive");
  GoalRegion goal;
  State from = State::Zero(3);
  Expansion motion;

  StraightThroughTheGoal() {
    goal.goal = State::Zero(3);
    goal.goal[0] = 5.0;
    goal.position_tolerance = 0.5;
    Control u(2);
    u << 1.0, 0.0;
    motion = {from, u, 0, 0.0};
    while (motion.new_state[0] < 10.0 - 1e-9) {
      motion.new_state = system->step(motion.new_state, u);
      ++motion.steps;
    }
  }
};

TEST(GoalAlongMotion, CutsAMotionAtItsFirstStepInTheGoal) {
  StraightThroughTheGoal s;
  const int full_steps = s.motion.steps;
  ASSERT_FALSE(s.goal.contains(s.motion.new_state));
  ASSERT_TRUE(reachesGoalAlong(*s.system, s.goal, 6.0, s.from, s.motion));
  EXPECT_LT(s.motion.steps, full_steps);
  EXPECT_TRUE(s.goal.contains(s.motion.new_state));
  EXPECT_NEAR(s.motion.new_state[0], 4.5, 0.1 + 1e-9);  // the first step of 0.1 m inside
  EXPECT_NEAR(s.motion.length, s.motion.new_state[0], 1e-9);
  // The cut motion is what its control and step count re-integrate to.
  State x = s.from;
  for (int k = 0; k < s.motion.steps; ++k) x = s.system->step(x, s.motion.control);
  EXPECT_EQ(x, s.motion.new_state);
}

TEST(GoalAlongMotion, LeavesTheMotionWholeWhenOffOrWhenItEndsFarther) {
  for (const double within : {0.0, 4.0}) {  // the end is 5 m from the goal
    StraightThroughTheGoal s;
    const Expansion before = s.motion;
    EXPECT_FALSE(reachesGoalAlong(*s.system, s.goal, within, s.from, s.motion)) << within;
    EXPECT_EQ(s.motion.steps, before.steps) << within;
    EXPECT_EQ(s.motion.new_state, before.new_state) << within;
  }
}

std::unique_ptr<Extender> monteCarlo(ControlSource source, const Scenario& scenario,
                                     const std::vector<std::pair<std::string, std::string>>& settings) {
  std::unique_ptr<ExtenderFactory> factory = makeMonteCarloExtenderFactory(source);
  ParamSet params;
  factory->declareParams(params);
  factory->declareBidirectionalParams(params);
  for (const auto& [name, value] : settings) params.set(name, value);
  PlanningProblem problem;
  problem.scenario = &scenario;
  return factory->make(problem);
}

std::uint64_t attemptsOfOneExpansion(Extender& extender, const Scenario& scenario, ExtendRole role) {
  PlannerStatistics stats;
  Rng rng(3);
  extender.extend(scenario.start, 0, scenario.goal.goal, TreeDirection::kForward, role, rng, stats);
  return stats.propagation_attempts;
}

TEST(RandomPropagations, SetsKOfTheRandomStepAlone) {
  const Scenario scenario = shipped("easy");
  for (const ControlSource source : {ControlSource::kSampled, ControlSource::kBundle}) {
    const auto official = monteCarlo(source, scenario, {{"propagations", "7"}, {"random_propagations", "1"}});
    EXPECT_EQ(attemptsOfOneExpansion(*official, scenario, ExtendRole::kRandom), 1u);
    EXPECT_EQ(attemptsOfOneExpansion(*official, scenario, ExtendRole::kExplore), 7u);
    EXPECT_EQ(attemptsOfOneExpansion(*official, scenario, ExtendRole::kExploit), 7u);
    const auto ours = monteCarlo(source, scenario, {{"propagations", "7"}});
    EXPECT_EQ(attemptsOfOneExpansion(*ours, scenario, ExtendRole::kRandom), 7u);
  }
}

// Draws from the start node until it has none left: with untried_edges = 5 and K = 2, the node
// tries 2, 2 and 1 distinct edges and then nothing; with replacement it never runs out.
TEST(UntriedEdges, ANodeDrawsEachOfItsFirstNEdgesOnceThenNone) {
  const Scenario scenario = shipped("easy");
  const auto official = monteCarlo(ControlSource::kBundle, scenario, {{"propagations", "2"}, {"untried_edges", "5"}});
  PlannerStatistics stats;
  Rng rng(9);
  std::vector<std::uint64_t> attempts;
  std::set<std::pair<double, double>> controls;
  for (int i = 0; i < 4; ++i) {
    const std::uint64_t before = stats.propagation_attempts;
    const auto e = official->extend(scenario.start, 0, scenario.goal.goal, TreeDirection::kForward, ExtendRole::kExplore, rng, stats);
    attempts.push_back(stats.propagation_attempts - before);
    if (e) controls.insert({e->control[0], e->control[1]});
  }
  EXPECT_EQ(attempts, (std::vector<std::uint64_t>{2, 2, 1, 0}));
  EXPECT_GE(controls.size(), 2u);
  // Another node keeps its own list.
  const std::uint64_t before = stats.propagation_attempts;
  official->extend(scenario.start, 1, scenario.goal.goal, TreeDirection::kForward, ExtendRole::kExplore, rng, stats);
  EXPECT_EQ(stats.propagation_attempts - before, 2u);

  const auto ours = monteCarlo(ControlSource::kBundle, scenario, {{"propagations", "2"}});
  for (int i = 0; i < 4; ++i) EXPECT_EQ(attemptsOfOneExpansion(*ours, scenario, ExtendRole::kExplore), 2u) << i;
}

// reverse_propagation=integrated: a reverse-tree expansion's new node is the node integrated
// backward with the expansion's control, whatever the node's speeds (the tread speeds saturate,
// so integrating it forward again need not come back exactly); the placed edge starts at the
// edge's own start speeds instead.
TEST(ReversePropagation, IntegratedReverseEdgesLeadBackToTheirNode) {
  const Scenario scenario = shipped("official/treaded");
  const System& system = *scenario.system;
  for (const std::string how : {"integrated", "placed"}) {
    std::unique_ptr<ExtenderFactory> factory = makeBundleExtenderFactory(
        {.explore = "biased_skip_n", .exploit = "biased_skip_n", .exploit_alternative = "random", .random = "random_single"});
    ParamSet params;
    factory->declareParams(params);
    factory->declareBidirectionalParams(params);
    params.set("reverse_propagation", how);
    PlanningProblem problem;
    problem.scenario = &scenario;
    std::unique_ptr<Extender> extender = factory->make(problem);
    Rng rng(2);
    PlannerStatistics stats;
    double worst = 0.0;
    int expansions = 0;
    for (int i = 0; i < 40; ++i) {
      State node = scenario.goal.goal;
      node[3] = rng.uniform(-1.0, 1.0);  // tread speeds no edge has exactly
      node[4] = rng.uniform(-1.0, 1.0);
      State target = node;
      target[0] += rng.uniform(-3.0, 3.0);
      target[1] -= rng.uniform(1.0, 3.0);
      const auto e = extender->extend(node, -1, target, TreeDirection::kBackward, ExtendRole::kExplore, rng, stats);
      if (!e) continue;
      ++expansions;
      State x = node;
      for (int k = 0; k < e->steps; ++k) x = system.stepBy(x, e->control, -system.dt());
      worst = std::max(worst, system.distance(x, e->new_state));
    }
    ASSERT_GT(expansions, 10) << how;
    if (how == "integrated") EXPECT_EQ(worst, 0.0);
    else EXPECT_GT(worst, 1e-3);
  }
}

}  // namespace
}  // namespace bboe
