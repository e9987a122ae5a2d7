# Steering by trajectory optimisation (Ceres): the goal connection and shortcuts use it.
add_library(bboe_steering STATIC optimized_steer.cc)
target_link_libraries(bboe_steering PUBLIC bboe_systems PRIVATE Ceres::ceres)

bboe_add_gtest(optimized_steer_test SOURCES optimized_steer_test.cc LIBS bboe_steering)
