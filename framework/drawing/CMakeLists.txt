# SVG drawings of worlds, robots, trees and paths. Saving reuses the solution library's atomic
# file writer.
add_library(bboe_drawing STATIC
  svg.cc
  scenario_drawing.cc
)
target_link_libraries(bboe_drawing PUBLIC bboe_world bboe_systems bboe_scenario bboe_solution fmt::fmt)

bboe_add_gtest(svg_test SOURCES svg_test.cc LIBS bboe_drawing)
