# Planner-independent machinery: parameters, termination, statistics, nearest neighbours,
# the planner facade and its registry.
add_library(bboe_planning STATIC
  param_set.cc
  planner.cc
  planner_statistics.cc
  state_kd_tree.cc
)
target_link_libraries(bboe_planning PUBLIC bboe_scenario bboe_solution bboe_systems nanoflann::nanoflann nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen)

bboe_add_gtest(bboe_planning_test
  SOURCES param_set_test.cc planner_test.cc state_kd_tree_test.cc
  LIBS bboe_planning)
