# Post-smoothing: shortcuts, then time scaling along the path (exact time-optimal passes, a
# Ceres jerk refinement).
add_library(bboe_smoothing STATIC
  velocity_layout.cc
  speed_profile.cc
  time_optimal_profile.cc
  jerk_refinement.cc
  input_path.cc
  retiming.cc
  step_rounding.cc
  shortcut.cc
  smoother.cc
)
target_link_libraries(bboe_smoothing PUBLIC bboe_solution bboe_scenario bboe_validation bboe_systems bboe_world bboe_steering
                      PRIVATE Ceres::ceres fmt::fmt)

bboe_add_gtest(smoother_test SOURCES smoother_test.cc LIBS bboe_smoothing)
bboe_add_gtest(time_optimal_profile_test SOURCES time_optimal_profile_test.cc LIBS bboe_smoothing)
bboe_add_gtest(shortcut_test SOURCES shortcut_test.cc LIBS bboe_smoothing)
bboe_add_benchmark(smoothing_benchmark SOURCES smoothing_benchmark.cc LIBS bboe_smoothing bboe_scenario)
