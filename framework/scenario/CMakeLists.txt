# Scenario files (dynobench problems plus extensions) and the randomized benchmark worlds.
add_library(bboe_scenario STATIC
  yaml_field.cc
  goal_region.cc
  scenario.cc
  scenario_yaml_writer.cc
  free_space_grid.cc
  random_scenario.cc
)
target_link_libraries(bboe_scenario PUBLIC bboe_world bboe_systems yaml-cpp fmt::fmt)

bboe_add_gtest(scenario_test SOURCES scenario_test.cc spatial_scenario_test.cc LIBS bboe_scenario)
bboe_add_gtest(free_space_grid_test SOURCES free_space_grid_test.cc LIBS bboe_scenario)
bboe_add_gtest(random_scenario_test SOURCES random_scenario_test.cc LIBS bboe_scenario)
