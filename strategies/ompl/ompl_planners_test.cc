// The OMPL adapters against our own System, goal region and validator, and the five OMPL
// planners on a small two-box diff_drive scenario (success and validation, never time).
#include "strategies/ompl/ompl_planners.h"
#include "strategies/registries.h"

#include <gtest/gtest.h>

#include <numbers>
#include <ompl/base/ScopedState.h>
#include <ompl/control/SpaceInformation.h>

#include "framework/core/angles.h"
#include "framework/validation/validator.h"
#include "strategies/ompl/ompl_problem.h"
#include "strategies/ompl/ompl_space.h"
#include "systems/system_registry.h"

namespace bboe {
namespace {

// Two walls, x 4.5..5.5, leave a gap at y 4..6 between the start (lower left) and the goal
// (upper right).
constexpr const char* kEasyYaml = R"(
name: ompl_easy
environment:
  min: [0, 0]
  max: [10, 10]
  obstacles:
    - type: box
      center: [5, 2]
      size: [1, 4]
    - type: box
      center: [5, 8]
      size: [1, 4]
robots:
  - type: diff_drive
    start: [1.5, 2, 0]
    goal: [8.5, 8, 0]
goal_tolerance:
  position: 0.5
)";

// Every test seeds first, so whichever runs first in a process seeds OMPL before any OMPL
// object exists.
constexpr std::uint64_t kProcessSeed = 1;

class OmplTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(omplSeedOnce(kProcessSeed)); }
  static const Scenario& easy() {
    static const Scenario scenario = parseScenario(kEasyYaml, "ompl_easy.yaml", systemRegistry());
    return scenario;
  }
};

TEST_F(OmplTest, AFurtherSeedDoesNotTakeEffectInTheSameProcess) {
  EXPECT_FALSE(omplSeedOnce(kProcessSeed + 1));
  EXPECT_TRUE(omplSeedOnce(kProcessSeed));
  EXPECT_EQ(omplProcessSeed(), kProcessSeed);
}

TEST_F(OmplTest, PropagatorAgreesWithSystemStep) {
  const System& system = *easy().system;
  const ompl_adapter::OmplProblem problem = ompl_adapter::makeOmplProblem(easy());
  const ompl::control::SpaceInformation& si = *problem.si;
  EXPECT_DOUBLE_EQ(si.getPropagationStepSize(), system.dt());
  EXPECT_EQ(si.getMinControlDuration(), static_cast<unsigned>(system.minEdgeSteps()));
  EXPECT_EQ(si.getMaxControlDuration(), static_cast<unsigned>(system.maxEdgeSteps()));

  const ompl::base::StateSpace& space = *si.getStateSpace();
  ompl::base::ScopedState<> from(si.getStateSpace());
  ompl::base::ScopedState<> to(si.getStateSpace());
  ompl::control::Control* control = si.allocControl();
  const Control lower = system.controlBounds().lower;
  const Control upper = system.controlBounds().upper;
  // Yaw near +pi makes the turning controls wrap it.
  for (const double yaw : {0.0, 3.1, -2.0}) {
    State x0(3);
    x0 << 2.0, 3.0, yaw;
    for (const Control& u : {lower, upper, Control(0.5 * (lower + upper)), Control((Control(2) << upper[0], lower[1]).finished())}) {
      for (const int steps : {1, 5, 20}) {
        ompl_adapter::toOmpl(space, x0, from.get());
        ompl_adapter::toOmpl(u, control);
        si.propagate(from.get(), control, steps, to.get());
        const State actual = ompl_adapter::fromOmpl(space, to.get());
        State expected = x0;
        for (int k = 0; k < steps; ++k) expected = system.step(expected, u);
        EXPECT_NEAR(actual[0], expected[0], 1e-12);
        EXPECT_NEAR(actual[1], expected[1], 1e-12);
        EXPECT_NEAR(angleDifference(actual[2], expected[2]), 0.0, 1e-12);
      }
    }
  }
  si.freeControl(control);
}

TEST_F(OmplTest, GoalIsOurGoalRegion) {
  const ompl_adapter::OmplProblem problem = ompl_adapter::makeOmplProblem(easy());
  const ompl::base::StateSpace& space = *problem.si->getStateSpace();
  const ompl::base::Goal& goal = *problem.pdef->getGoal();
  ompl::base::ScopedState<> s(problem.si->getStateSpace());
  for (const double dx : {0.0, 0.3, 0.49, 0.51, 2.0}) {
    State x = easy().goal.goal;
    x[0] -= dx;
    ompl_adapter::toOmpl(space, x, s.get());
    double distance = 0.0;
    EXPECT_EQ(goal.isSatisfied(s.get(), &distance), easy().goal.contains(x)) << dx;
    EXPECT_NEAR(distance, dx - easy().goal.position_tolerance, 1e-12);
  }
}


TEST_F(OmplTest, BuiltinsDeclareOmplDefaults) {
  for (const char* name : {"ompl.rrt", "ompl.sst", "ompl.kpiece1", "ompl.pdst", "ompl.est"})
    EXPECT_NE(plannerRegistry().find(name), nullptr) << name;
  EXPECT_EQ(plannerRegistry().make("ompl.rrt")->params().values()["goal_bias"], 0.05);
  const nlohmann::json sst = plannerRegistry().make("ompl.sst")->params().values();
  EXPECT_EQ(sst["selection_radius"], 0.2);
  EXPECT_EQ(sst["pruning_radius"], 0.1);
  EXPECT_EQ(plannerRegistry().make("ompl.kpiece1")->params().values()["border_fraction"], 0.8);
}

class SolvesEasy : public OmplTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(SolvesEasy, SeedsOneToTenSolveAndValidate) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::unique_ptr<Planner> planner = plannerRegistry().make(GetParam());
    PlanningProblem problem;
    problem.scenario = &easy();
    problem.seed = seed;
    const PlanResult result = planner->solve(problem, Termination(10.0));
    const Solution& s = result.solution;
    ASSERT_TRUE(s.solved) << GetParam() << " seed " << seed << ": " << s.statistics.dump();
    const ValidationReport report = validateSolution(easy(), s);
    EXPECT_TRUE(report.valid) << GetParam() << " seed " << seed << ": " << report.verdict;
    EXPECT_NEAR(report.recomputed_cost, s.cost, 1e-6 * std::max(1.0, s.cost));
    EXPECT_EQ(s.planner_params["ompl_seed"], kProcessSeed);
    EXPECT_TRUE(s.planner_params.contains("ompl_settings"));
    EXPECT_GT(result.statistics.propagation_attempts, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(OmplPlanners, SolvesEasy,
                         ::testing::Values("ompl.rrt", "ompl.sst", "ompl.kpiece1", "ompl.pdst", "ompl.est"),
                         [](const auto& info) {
                           std::string name = info.param;
                           return name.substr(name.find('.') + 1);
                         });

}  // namespace
}  // namespace bboe
