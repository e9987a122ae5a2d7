#include "framework/bundle/edge_propagator.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "framework/bundle/bundle_identity_check.h"
#include "framework/bundle/edge_placement.h"

namespace bboe {
namespace {

// Round-to-nearest float keeps a relative error of at most 2^-24.
constexpr double kFloatRelativeError = 0x1.0p-24;
// Far above the ~1e-15 relative difference between transforming a stored double trajectory and
// integrating the same control at the placed pose, for worlds up to kilometres across.
constexpr double kDoubleSlack = 1e-9;

}  // namespace

double floatTrajectoryMargin(const System& system, double max_position_magnitude) {
  const double position_components = system.spatial() ? 3.0 : 2.0;
  const double position_error = std::sqrt(position_components) * max_position_magnitude * kFloatRelativeError;
  const double angle_error = std::numbers::pi * kFloatRelativeError;  // angles are stored wrapped
  const double turning_error =
      static_cast<double>(system.angleIndices().size()) * angle_error * system.boundingRadius();
  return position_error + turning_error + kDoubleSlack;
}

EdgePropagator::EdgePropagator(const System& system, const EdgeBundle& bundle, const World& world)
    : system_(&system),
      bundle_(&bundle),
      exact_(system, world),
      inflated_(system, world, floatTrajectoryMargin(system, bundle.maxTrajectoryPositionMagnitude())) {
  requireBundleMatches(bundle.identity(), system, "<bundle>");
}

EdgeMotion EdgePropagator::propagate(std::size_t edge, const State& x, ValidityWorkspace& ws) const {
  EdgeMotion motion;
  motion.steps = bundle_->steps(edge);
  motion.valid_steps = exact_.propagate(x, bundle_->control(edge), motion.steps, motion.state, ws);
  return motion;
}

int EdgePropagator::checkPlaced(std::size_t edge, const State& start, const Pose& pose, ValidityWorkspace& ws) const {
  const int steps = bundle_->steps(edge);
  SweptMotion motion(inflated_, start, bundle_->control(edge), steps * system_->dt(), ws);
  for (int k = 0; k < steps; ++k) {
    if (!motion.stepTo(placedTrajectoryState(*system_, *bundle_, edge, k, pose))) return k;
  }
  return steps;
}

EdgeMotion EdgePropagator::extend(std::size_t edge, const State& x, ValidityWorkspace& ws) const {
  if (bundle_->nonPoseDim() > 0) return propagate(edge, x, ws);
  EdgeMotion motion;
  motion.steps = bundle_->steps(edge);
  motion.valid_steps = checkPlaced(edge, x, system_->poseOf(x), ws);
  // A partial placed motion ends on a float-rounded state, which must never become a tree state.
  if (motion.success()) motion.state = placedEnd(*system_, *bundle_, edge, x);
  return motion;
}

EdgeMotion EdgePropagator::extendBackward(std::size_t edge, const State& g, ValidityWorkspace& ws) const {
  EdgeMotion motion;
  motion.steps = bundle_->steps(edge);
  motion.state = placedStartBackward(*system_, *bundle_, edge, g);
  if (!exact_.isValid(motion.state, ws)) return motion;
  motion.valid_steps = checkPlaced(edge, motion.state, backwardStartPose(*system_, *bundle_, edge, g), ws);
  return motion;
}

EdgeMotion EdgePropagator::integrateBackward(std::size_t edge, const State& g, ValidityWorkspace& ws) const {
  EdgeMotion motion;
  motion.steps = bundle_->steps(edge);
  const Control u = bundle_->control(edge);
  motion.state = g;
  SweptMotion sweep(exact_, g, u, -motion.steps * system_->dt(), ws);
  for (; motion.valid_steps < motion.steps; ++motion.valid_steps) {
    State previous = system_->stepBy(motion.state, u, -system_->dt());
    if (!sweep.stepTo(previous)) break;
    motion.state = std::move(previous);
  }
  return motion;
}

}  // namespace bboe
