#include "strategies/ompl/ompl_problem.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "framework/core/angles.h"
#include "framework/world/state_validity_checker.h"
#include "strategies/ompl/ompl_space.h"

namespace bboe::ompl_adapter {
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

class SystemPropagator : public oc::StatePropagator {
 public:
  SystemPropagator(const oc::SpaceInformationPtr& si, const Scenario& scenario, std::shared_ptr<OmplCounters> counters)
      : oc::StatePropagator(si),
        system_(*scenario.system),
        checker_(*scenario.system, scenario.world),
        counters_(std::move(counters)) {}

  bool canPropagateBackward() const override { return false; }

  // OMPL asks for one propagation step at a time (duration = dt); longer durations are
  // applied as whole steps, so OMPL's states are exactly System::step's.
  //
  // OMPL's control planners check the state after each propagation, never the motion into it,
  // so the sweep is checked here: a step whose sweep collides yields a NaN state, which the
  // validity checker refuses, and OMPL stops the motion before it as for any invalid state.
  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    PhaseTimer timer(counters_->phases.propagation_s);
    const ob::StateSpace& space = *si_->getStateSpace();
    const Control u = fromOmpl(*si_->getControlSpace(), control);
    State x = fromOmpl(space, state);
    const long steps = std::lround(duration / system_.dt());
    SweptMotion sweep(checker_, x, u, static_cast<double>(steps) * system_.dt(), workspace_);
    for (long k = 0; k < steps; ++k) {
      x = system_.step(x, u);
      if (!sweep.stepTo(x)) {
        x.setConstant(std::numeric_limits<double>::quiet_NaN());
        break;
      }
    }
    counters_->integration_steps += steps;
    toOmpl(space, x, result);
  }

 private:
  const System& system_;
  bboe::StateValidityChecker checker_;  // qualified: OMPL's base class has the same name
  mutable ValidityWorkspace workspace_;  // OMPL propagates from the planning thread only
  std::shared_ptr<OmplCounters> counters_;
};

class ScenarioValidityChecker : public ob::StateValidityChecker {
 public:
  ScenarioValidityChecker(const ob::SpaceInformationPtr& si, const Scenario& scenario,
                          std::shared_ptr<OmplCounters> counters)
      : ob::StateValidityChecker(si), checker_(*scenario.system, scenario.world), counters_(std::move(counters)) {}

  bool isValid(const ob::State* state) const override {
    PhaseTimer timer(counters_->phases.collision_s);
    ++counters_->validity_checks;
    return checker_.isValid(fromOmpl(*si_->getStateSpace(), state), workspace_);
  }

 private:
  bboe::StateValidityChecker checker_;  // qualified: OMPL's base class has the same name
  mutable ValidityWorkspace workspace_;  // OMPL calls isValid from the planning thread only
  std::shared_ptr<OmplCounters> counters_;
};

class CountingControlSampler : public oc::RealVectorControlUniformSampler {
 public:
  CountingControlSampler(const oc::ControlSpace* space, std::shared_ptr<OmplCounters> counters)
      : oc::RealVectorControlUniformSampler(space), counters_(std::move(counters)) {}

  // Every other sampling call of OMPL's ControlSampler ends here.
  void sample(oc::Control* control) override {
    ++counters_->control_samples;
    oc::RealVectorControlUniformSampler::sample(control);
  }

 private:
  std::shared_ptr<OmplCounters> counters_;
};

// Sampleable, so that the planners' goal bias has something to sample: (x, y) uniform in the
// tolerance disc, yaw within its tolerance (or free), other components uniform in bounds (the
// goal's own for a ball in the system's distance).
class ScenarioGoal : public ob::GoalSampleableRegion {
 public:
  ScenarioGoal(const ob::SpaceInformationPtr& si, const bboe::GoalRegion& goal)
      : ob::GoalSampleableRegion(si), goal_(goal), sampler_(si->allocStateSampler()) {}

  double distanceGoal(const ob::State* state) const override {
    return positionDistance(fromOmpl(*si_->getStateSpace(), state), goal_.goal, goal_.placement) - goal_.positionRadius();
  }

  bool isSatisfied(const ob::State* state) const override {
    return goal_.contains(fromOmpl(*si_->getStateSpace(), state));
  }

  bool isSatisfied(const ob::State* state, double* distance) const override {
    if (distance != nullptr) *distance = distanceGoal(state);
    return isSatisfied(state);
  }

  void sampleGoal(ob::State* state) const override {
    sampler_->sampleUniform(state);
    const ob::StateSpace& space = *si_->getStateSpace();
    State x = fromOmpl(space, state);
    const double radius = goal_.positionRadius() * std::sqrt(rng_.uniform01());
    const double direction = rng_.uniformReal(-std::numbers::pi, std::numbers::pi);
    x[0] = goal_.goal[0] + radius * std::cos(direction);
    x[1] = goal_.goal[1] + radius * std::sin(direction);
    // A spatial goal's samples keep its height: a disc inside the ball of positions.
    if (goal_.placement == Placement::kSpatial) x[2] = goal_.goal[2];
    if (goal_.yaw_tolerance >= 0.0 && goal_.placement == Placement::kPlanar)
      x[2] = wrapAngle(goal_.goal[2] + rng_.uniformReal(-goal_.yaw_tolerance, goal_.yaw_tolerance));
    // A whole-state ball or component tolerances also hold the goal's other components.
    if (goal_.constrainsBeyondPose()) {
      for (Eigen::Index i = 3; i < x.size(); ++i) x[i] = goal_.goal[i];  // after the pose
    }
    toOmpl(space, x, state);
  }

  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  const bboe::GoalRegion& goal_;  // qualified: OMPL's base class has the same name
  ob::StateSamplerPtr sampler_;
  mutable ompl::RNG rng_;
};

}  // namespace

OmplProblem makeOmplProblem(const Scenario& scenario) {
  const System& system = *scenario.system;
  OmplProblem problem;
  problem.counters = std::make_shared<OmplCounters>();
  const ob::StateSpacePtr space = makeStateSpace(system, scenario.world);
  const oc::ControlSpacePtr controls = makeControlSpace(space, system);
  controls->setControlSamplerAllocator([counters = problem.counters](const oc::ControlSpace* cs) {
    return std::make_shared<CountingControlSampler>(cs, counters);
  });

  problem.si = std::make_shared<oc::SpaceInformation>(space, controls);
  problem.si->setStatePropagator(std::make_shared<SystemPropagator>(problem.si, scenario, problem.counters));
  problem.si->setStateValidityChecker(
      std::make_shared<ScenarioValidityChecker>(problem.si, scenario, problem.counters));
  problem.si->setPropagationStepSize(system.dt());
  problem.si->setMinMaxControlDuration(system.minEdgeSteps(), system.maxEdgeSteps());
  problem.si->setup();

  problem.pdef = std::make_shared<ob::ProblemDefinition>(problem.si);
  ob::ScopedState<> start(space);
  toOmpl(*space, scenario.start, start.get());
  problem.pdef->addStartState(start);
  problem.pdef->setGoal(std::make_shared<ScenarioGoal>(problem.si, scenario.goal));
  return problem;
}

}  // namespace bboe::ompl_adapter
