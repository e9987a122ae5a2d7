# Edge-selection strategies, extenders, the two tree directionalities and the named planners.
# Every source of selection/ but its tests is a strategy (or the registry): the folder is globbed
# so that a new strategy is its file and its registration line only.
file(GLOB selection_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/selection/*.cc)
list(FILTER selection_sources EXCLUDE REGEX "_test\\.cc$")
add_library(bboe_strategies STATIC
  ${selection_sources}
  search/search_tree.cc
  search/tree_search.cc
  search/state_sampler.cc
  search/goal_along_motion.cc
  search/unidirectional_search.cc
  search/bidirectional_search.cc
  search/connect_search.cc
  search/rrt_star_search.cc
  search/sst_search.cc
  search/best_first_search.cc
  extender.cc
  bundle_extender.cc
  monte_carlo_extender.cc
  checked_motion.cc
  goal_connection/goal_connection.cc
  goal_connection/goal_connected_planner.cc
  register_builtins.cc
  plugins.cc
)
target_link_libraries(bboe_strategies PUBLIC bboe_planning bboe_bundle bboe_world bboe_scenario bboe_systems bboe_solution
                      bboe_steering PRIVATE ${CMAKE_DL_LIBS})

if(BBOE_HAVE_OMPL)
  add_subdirectory(ompl)
  target_link_libraries(bboe_strategies PUBLIC bboe_ompl_planners)
endif()

bboe_add_gtest(bboe_edge_selection_test
  SOURCES selection/edge_selection_test.cc
  LIBS bboe_strategies)

bboe_add_gtest(bboe_planners_test
  SOURCES planners_test.cc spatial_planners_test.cc
  LIBS bboe_strategies bboe_validation)

bboe_add_gtest(bboe_bundle_extender_test
  SOURCES bundle_extender_test.cc
  LIBS bboe_strategies)

bboe_add_gtest(bboe_bidirectional_search_test
  SOURCES search/bidirectional_search_test.cc
  LIBS bboe_strategies)

bboe_add_gtest(bboe_rrt_star_test
  SOURCES search/rrt_star_search_test.cc
  LIBS bboe_strategies bboe_validation)

bboe_add_gtest(bboe_sst_test
  SOURCES search/sst_search_test.cc
  LIBS bboe_strategies bboe_validation)

bboe_add_gtest(bboe_goal_connection_test
  SOURCES goal_connection/goal_connection_test.cc
  LIBS bboe_strategies bboe_validation)

bboe_add_gtest(bboe_official_choices_test
  SOURCES search/official_choices_test.cc
  LIBS bboe_strategies)

bboe_add_gtest(bboe_connect_search_test
  SOURCES search/connect_search_test.cc
  LIBS bboe_strategies bboe_validation)
