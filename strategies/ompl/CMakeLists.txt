# OMPL's control planners as BBoE planners (only when OMPL is found; see strategies/CMakeLists.txt).
add_library(bboe_ompl_planners STATIC
  ompl_seed.cc
  ompl_space.cc
  ompl_problem.cc
  ompl_planner.cc
  register_ompl_planners.cc
)
# bboe_planning's builtinPlanners() needs bboe_strategies' registerBuiltinPlanners, which calls
# registerOmplPlanners: the test links bboe_strategies.
target_link_libraries(bboe_ompl_planners PUBLIC bboe_planning bboe_scenario bboe_world bboe_systems PRIVATE OMPL::ompl)
target_compile_definitions(bboe_ompl_planners PUBLIC BBOE_HAVE_OMPL=1)

bboe_add_gtest(bboe_ompl_planners_test
  SOURCES ompl_planners_test.cc
  LIBS bboe_strategies bboe_validation OMPL::ompl)
