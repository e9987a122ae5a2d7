#include "framework/drawing/scenario_drawing.h"

namespace bboe {

SvgDrawing drawScenario(const Scenario& scenario) {
  SvgDrawing drawing(scenario.world.bounds());
  drawing.addWorld(scenario.world);

  const Point2 goal{scenario.goal.goal[0], scenario.goal.goal[1]};
  drawing.addCircle(goal, scenario.goal.positionRadius(), SvgStyle{"red", "red", 0.15, 0.02, "goal-region"});

  Footprint footprint;
  scenario.system->footprint(scenario.start, footprint);
  drawing.addFootprint(footprint, "green");
  scenario.system->footprint(scenario.goal.goal, footprint);
  drawing.addFootprint(footprint, "red");

  const double label_offset = scenario.system->boundingRadius() + 0.1;
  drawing.addText({scenario.start[0] + label_offset, scenario.start[1] + label_offset}, "start", "green");
  drawing.addText({goal.x + label_offset, goal.y + label_offset}, "goal", "red");
  return drawing;
}

}  // namespace bboe
