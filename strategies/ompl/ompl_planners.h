#pragma once
// OMPL's control planners as BBoE planners: ompl.rrt, ompl.sst, ompl.kpiece1, ompl.pdst and
// ompl.est, each planning directly with our System::step, StateValidityChecker and goal
// region. Only built when OMPL is found (BBOE_HAVE_OMPL). Seeding: see ompl_seed.h.

#include "framework/planning/planner_registry.h"
#include "strategies/ompl/ompl_seed.h"

namespace bboe {

void registerOmplPlanners(PlannerRegistry& registry);

}  // namespace bboe
