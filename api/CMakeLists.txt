# The public facade, bboe/bboe.h: what a program that embeds BBoE calls first.
add_library(bboe_api STATIC bboe.cc)
target_include_directories(bboe_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(bboe_api PUBLIC bboe_strategies bboe_validation bboe_bundle bboe_scenario)
