# The independent solution validator: System and World only, nothing from the planners.
add_library(bboe_validation STATIC
  validator.cc
)
target_link_libraries(bboe_validation PUBLIC bboe_solution bboe_scenario bboe_world bboe_systems PRIVATE fmt::fmt)

bboe_add_gtest(validator_test SOURCES validator_test.cc LIBS bboe_validation)
