# Each sub-folder owns one library; bboe_framework joins them.
add_subdirectory(world)
add_subdirectory(scenario)
add_subdirectory(solution)
add_subdirectory(validation)
add_subdirectory(drawing)
add_subdirectory(bundle)
add_subdirectory(planning)
add_subdirectory(steering)
add_subdirectory(optimization)
add_subdirectory(smoothing)

add_library(bboe_framework INTERFACE)
target_link_libraries(bboe_framework INTERFACE bboe_world bboe_scenario bboe_solution bboe_validation bboe_drawing bboe_bundle bboe_planning bboe_steering bboe_smoothing)
