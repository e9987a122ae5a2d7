add_library(bboe_world STATIC
  obstacle_grid.cc
  obstacle_inflation.cc
  world.cc
  world_area.cc
  state_validity_checker.cc)
target_link_libraries(bboe_world PUBLIC bboe_systems Eigen3::Eigen PRIVATE CGAL::CGAL)

bboe_add_gtest(obstacle_grid_test SOURCES obstacle_grid_test.cc LIBS bboe_world)
bboe_add_gtest(world_test SOURCES world_test.cc spatial_world_test.cc LIBS bboe_world)
bboe_add_gtest(obstacle_inflation_test SOURCES obstacle_inflation_test.cc LIBS bboe_world)
bboe_add_gtest(state_validity_checker_test SOURCES state_validity_checker_test.cc LIBS bboe_world bboe_systems)

bboe_add_benchmark(collision_benchmark SOURCES collision_benchmark.cc LIBS bboe_scenario bboe_world bboe_systems)
