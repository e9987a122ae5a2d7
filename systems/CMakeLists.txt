# The robot models. A new system is one .h/.cc pair, one model YAML and one line in
# registerBuiltinSystems (system_registry.cc).
set(BBOE_SYSTEM_MODELS
  ${CMAKE_CURRENT_SOURCE_DIR}/models/diff_drive.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/models/unicycle.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/models/car_with_trailer.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/models/official_unicycle.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/models/official_car_with_trailer.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/models/treaded_vehicle.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/models/quadrotor_6d.yaml)
bboe_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded_models.cc
  FILES ${BBOE_SYSTEM_MODELS}
  SYMBOLS kDiffDriveModelYaml kUnicycleModelYaml kCarWithTrailerModelYaml kOfficialUnicycleModelYaml
          kOfficialCarWithTrailerModelYaml kTreadedVehicleModelYaml
          kQuadrotor6dModelYaml)

add_library(bboe_systems STATIC
  system.cc
  model_reader.cc
  base_description.cc
  diff_drive.cc
  unicycle.cc
  car_with_trailer.cc
  official_car_with_trailer.cc
  treaded_vehicle.cc
  quadrotor_6d.cc
  system_registry.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_models.cc)
target_link_libraries(bboe_systems PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt)

bboe_add_gtest(bboe_systems_test
  SOURCES
    system_test.cc
    diff_drive_test.cc
    unicycle_test.cc
    car_with_trailer_test.cc
    official_car_with_trailer_test.cc
    treaded_vehicle_test.cc
    quadrotor_6d_test.cc
    pose_transform_test.cc
    sweep_deviation_test.cc
    system_registry_test.cc
    model_reader_test.cc
  LIBS bboe_systems)

bboe_add_benchmark(bboe_systems_benchmark SOURCES system_benchmark.cc LIBS bboe_systems)
