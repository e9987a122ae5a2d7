# The solution file format and its atomic writer.
add_library(bboe_solution STATIC
  solution.cc
  dynobench_trajectory.cc
  solution_steps.cc
  atomic_file.cc
)
target_link_libraries(bboe_solution PUBLIC nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen bboe_systems yaml-cpp
                      PRIVATE bboe_scenario)

bboe_add_gtest(solution_test SOURCES solution_test.cc LIBS bboe_solution)
bboe_add_gtest(dynobench_trajectory_test SOURCES dynobench_trajectory_test.cc LIBS bboe_validation)
