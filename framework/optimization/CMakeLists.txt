# Whole-trajectory optimisation (Ceres multiple shooting): the anytime planners' improvement step.
add_library(bboe_optimization STATIC trajectory_optimizer.cc)
target_link_libraries(bboe_optimization PUBLIC bboe_systems PRIVATE bboe_solution Ceres::ceres fmt::fmt)

bboe_add_gtest(trajectory_optimizer_test SOURCES trajectory_optimizer_test.cc LIBS bboe_optimization)
bboe_add_benchmark(trajectory_optimizer_benchmark SOURCES trajectory_optimizer_benchmark.cc LIBS bboe_optimization)
