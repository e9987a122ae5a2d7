# Time-scaling post-smoother: a Ceres speed profile along a solution's own path.
add_library(bboe_smoothing STATIC
  velocity_layout.cc
  speed_profile.cc
  input_path.cc
  retiming.cc
  smoother.cc
)
target_link_libraries(bboe_smoothing PUBLIC bboe_solution bboe_scenario bboe_validation bboe_systems
                      PRIVATE Ceres::ceres fmt::fmt)

bboe_add_gtest(smoother_test SOURCES smoother_test.cc LIBS bboe_smoothing)
