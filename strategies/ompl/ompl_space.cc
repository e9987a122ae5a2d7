#include "strategies/ompl/ompl_space.h"

#include <algorithm>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace bboe::ompl_adapter {
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

constexpr double kCellsPerWorldSide = 20.0;

// The position, the components the world bounds: (x, y), the first subspace, and for a
// spatial world z, the second.
class PositionProjection : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, const World& world)
      : ob::ProjectionEvaluator(space), dimension_(world.spatial() ? 3 : 2) {
    ob::RealVectorBounds bounds(dimension_);
    bounds.setLow(0, world.bounds().min_x);
    bounds.setHigh(0, world.bounds().max_x);
    bounds.setLow(1, world.bounds().min_y);
    bounds.setHigh(1, world.bounds().max_y);
    if (world.spatial()) {
      bounds.setLow(2, world.spatialBounds().min_z);
      bounds.setHigh(2, world.spatialBounds().max_z);
    }
    setBounds(bounds);
  }

  unsigned int getDimension() const override { return dimension_; }

  void defaultCellSizes() override {
    cellSizes_.resize(dimension_);
    for (unsigned int i = 0; i < dimension_; ++i) cellSizes_[i] = (bounds_.high[i] - bounds_.low[i]) / kCellsPerWorldSide;
  }

  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* compound = state->as<ob::CompoundState>();
    const double* xy = compound->as<ob::RealVectorStateSpace::StateType>(0)->values;
    projection[0] = xy[0];
    projection[1] = xy[1];
    if (dimension_ == 3) projection[2] = compound->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
  }

 private:
  unsigned int dimension_;
};

bool isAngle(const System& system, int index) {
  const std::vector<int>& angles = system.angleIndices();
  return std::find(angles.begin(), angles.end(), index) != angles.end();
}

}  // namespace

ob::StateSpacePtr makeStateSpace(const System& system, const World& world) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  const Aabb& box = world.bounds();
  // (x, y) share one weight; a spatial system's z is a subspace of its own, bounded by the world.
  auto position = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds position_bounds(2);
  position_bounds.setLow(0, box.min_x);
  position_bounds.setHigh(0, box.max_x);
  position_bounds.setLow(1, box.min_y);
  position_bounds.setHigh(1, box.max_y);
  position->setBounds(position_bounds);
  space->addSubspace(position, system.distanceWeights()[0]);
  if (system.spatial()) {
    auto z = std::make_shared<ob::RealVectorStateSpace>(1);
    z->setBounds(world.spatialBounds().min_z, world.spatialBounds().max_z);
    space->addSubspace(z, system.distanceWeights()[2]);
  }

  const StateBounds& bounds = system.stateBounds();
  for (int i = system.spatial() ? 3 : 2; i < system.stateDim(); ++i) {
    if (isAngle(system, i)) {
      space->addSubspace(std::make_shared<ob::SO2StateSpace>(), system.distanceWeights()[i]);
      continue;
    }
    auto component = std::make_shared<ob::RealVectorStateSpace>(1);
    component->setBounds(bounds.lower[i], bounds.upper[i]);
    space->addSubspace(component, system.distanceWeights()[i]);
  }
  space->registerDefaultProjection(std::make_shared<PositionProjection>(space.get(), world));
  space->lock();
  return space;
}

oc::ControlSpacePtr makeControlSpace(const ob::StateSpacePtr& space, const System& system) {
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, system.controlDim());
  ob::RealVectorBounds bounds(system.controlDim());
  for (int i = 0; i < system.controlDim(); ++i) {
    bounds.setLow(i, system.controlBounds().lower[i]);
    bounds.setHigh(i, system.controlBounds().upper[i]);
  }
  controls->setBounds(bounds);
  return controls;
}

// The compound space numbers its real values in our State's order (x, y, then one per subspace).
void toOmpl(const ob::StateSpace& space, const State& x, ob::State* out) {
  for (int i = 0; i < x.size(); ++i) *space.getValueAddressAtIndex(out, i) = x[i];
}

State fromOmpl(const ob::StateSpace& space, const ob::State* state) {
  State x(space.getDimension());
  for (int i = 0; i < x.size(); ++i) x[i] = *space.getValueAddressAtIndex(state, i);
  return x;
}

void toOmpl(const Control& u, oc::Control* out) {
  double* values = out->as<oc::RealVectorControlSpace::ControlType>()->values;
  for (int i = 0; i < u.size(); ++i) values[i] = u[i];
}

Control fromOmpl(const oc::ControlSpace& controls, const oc::Control* control) {
  const double* values = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  Control u(controls.getDimension());
  for (int i = 0; i < u.size(); ++i) u[i] = values[i];
  return u;
}

}  // namespace bboe::ompl_adapter
