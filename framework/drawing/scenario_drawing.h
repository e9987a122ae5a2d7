#pragma once
// A scenario as a drawing: the world, the robot at start (green) and goal (red), and the goal
// region. Planners' trees and paths are added on top by their callers.

#include "framework/drawing/svg.h"
#include "framework/scenario/scenario.h"

namespace bboe {

SvgDrawing drawScenario(const Scenario& scenario);

}  // namespace bboe
