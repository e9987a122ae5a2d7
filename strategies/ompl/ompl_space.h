#pragma once
// Our states and controls as OMPL's. Internal to strategies/ompl: it includes OMPL headers,
// so only this folder's .cc files (and its tests) include it; ompl_planners.h stays OMPL-free.

#include <ompl/base/StateSpace.h>
#include <ompl/control/ControlSpace.h>

#include "framework/core/types.h"
#include "framework/world/world.h"
#include "systems/system.h"

namespace bboe::ompl_adapter {

// A compound space laid out as our State: (x, y) bounded by the world, then one subspace per
// further component (SO2 for angle components, the system's bounds for the rest), weighted
// by the system's distance weights. Its default projection is (x, y) with cells 1/20 of the
// world's extent, for KPIECE1, PDST and EST.
ompl::base::StateSpacePtr makeStateSpace(const System& system, const World& world);
// The system's control bounds as a RealVectorControlSpace.
ompl::control::ControlSpacePtr makeControlSpace(const ompl::base::StateSpacePtr& space, const System& system);

void toOmpl(const ompl::base::StateSpace& space, const State& x, ompl::base::State* out);
State fromOmpl(const ompl::base::StateSpace& space, const ompl::base::State* state);
void toOmpl(const Control& u, ompl::control::Control* out);
Control fromOmpl(const ompl::control::ControlSpace& controls, const ompl::control::Control* control);

}  // namespace bboe::ompl_adapter
