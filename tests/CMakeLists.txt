# End-to-end tests of the bboe executable: they run it as a child process, as a user would.
if(BBOE_BUILD_TESTS)
  add_library(bboe_test_child_process STATIC child_process.cc)

  bboe_add_gtest(sweep_end_to_end_test
    SOURCES sweep_end_to_end_test.cc
    LIBS bboe_test_child_process SQLite::SQLite3 fmt::fmt
    LABELS end_to_end)
  bboe_add_gtest(cli_end_to_end_test
    SOURCES cli_end_to_end_test.cc
    LIBS bboe_test_child_process
    LABELS end_to_end)
  bboe_add_gtest(smooth_end_to_end_test
    SOURCES smooth_end_to_end_test.cc
    LIBS bboe_test_child_process nlohmann_json::nlohmann_json
    LABELS end_to_end)

  # The registries extended with the example plug-in's strategy and planner, linked in.
  bboe_add_gtest(bboe_registries_test
    SOURCES registries_test.cc ${PROJECT_SOURCE_DIR}/examples/custom_strategy/best_few.cc
    LIBS bboe_strategies bboe_validation)

  foreach(test sweep_end_to_end_test cli_end_to_end_test smooth_end_to_end_test)
    target_compile_definitions(${test} PRIVATE BBOE_EXECUTABLE="$<TARGET_FILE:bboe>")
    add_dependencies(${test} bboe)
  endforeach()
  if(BBOE_HAVE_OMPL)
    target_compile_definitions(sweep_end_to_end_test PRIVATE BBOE_HAVE_OMPL=1)
  endif()

  # Sharded sweeps on a real one-node SLURM, brought up and torn down by the test; it needs root
  # (it installs Debian's SLURM and munge packages when missing) and skips with one line without.
  add_test(NAME Slurm.ShardedSweepsMergeToTheLocalResults
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.py $<TARGET_FILE:bboe> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Slurm.ShardedSweepsMergeToTheLocalResults PROPERTIES
                       SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 900 LABELS end_to_end
                       ENVIRONMENT "BBOE_CACHE_DIR=${PROJECT_BINARY_DIR}/bundle-cache")
endif()

# No result of an iteration-bound sweep depends on the machine's load or clock (issue 27): the
# same sweep quiet, beside busy processes on every core, and under a clock ten times fast
# (faketime); then the SLURM test above beside the same load.
if(BBOE_BUILD_TESTS)
  add_test(NAME Load.IterationBoundSweepsIgnoreLoadAndClock
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/load/clock_independence_test.py $<TARGET_FILE:bboe>)
  add_test(NAME Load.ShardedSweepsMergeToTheLocalResultsUnderLoad
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/load/clock_independence_test.py $<TARGET_FILE:bboe>
                   --slurm ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Load.IterationBoundSweepsIgnoreLoadAndClock Load.ShardedSweepsMergeToTheLocalResultsUnderLoad
                       PROPERTIES RUN_SERIAL TRUE TIMEOUT 900 LABELS end_to_end SKIP_RETURN_CODE 77
                       ENVIRONMENT "BBOE_CACHE_DIR=${PROJECT_BINARY_DIR}/bundle-cache")
endif()

# The documentation as a test: every shell block of README.md, docs/, experiments/README.md and
# paper/ runs in order on what the commands before it wrote (tests/docs/documented_commands_test.py).
# The pages name build/release, so only that build runs them.
if(BBOE_BUILD_TESTS AND PROJECT_BINARY_DIR STREQUAL "${PROJECT_SOURCE_DIR}/build/release")
  add_test(NAME Docs.EveryDocumentedCommandRuns
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/documented_commands_test.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Docs.EveryDocumentedCommandRuns PROPERTIES
                       TIMEOUT 1500 LABELS end_to_end ENVIRONMENT "BBOE_CACHE_DIR=${PROJECT_BINARY_DIR}/bundle-cache")
endif()

# The smoothing benchmark's stored inputs are what today's `bboe plan` writes (issue 24).
if(BBOE_BUILD_TESTS)
  add_test(NAME Smoothing.StoredInputsAreWhatTodaysPlanWrites
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/experiments/smoothing/make_inputs.py $<TARGET_FILE:bboe> --check)
  set_tests_properties(Smoothing.StoredInputsAreWhatTodaysPlanWrites PROPERTIES
                       TIMEOUT 600 LABELS end_to_end ENVIRONMENT "BBOE_CACHE_DIR=${PROJECT_BINARY_DIR}/bundle-cache")
endif()

# Those inputs are also clear between their steps, under an independent 20-sub-step re-check
# that shares no code with the planners, and `bboe validate` refuses solutions that are not
# (issue 27).
if(BBOE_BUILD_TESTS)
  add_test(NAME Certification.StoredSolutionsAreClearBetweenSteps
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/experiments/certification/substep_recheck_test.py $<TARGET_FILE:bboe>)
  set_tests_properties(Certification.StoredSolutionsAreClearBetweenSteps PROPERTIES TIMEOUT 600 LABELS end_to_end)
endif()

# The layer order (README, "Layout"): no include, target link or needed symbol points up it.
if(BBOE_BUILD_TESTS)
  add_test(NAME Layers.NothingPointsUpTheOrder
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers_test.py ${PROJECT_BINARY_DIR})
endif()

# The installed package builds examples/custom_strategy from a clean folder, whose own strategy
# then solves easy, validated, linked in and through `bboe --plugin`. Not under sanitizers: the
# example is built without them and could not link their instrumented libraries.
if(BBOE_BUILD_TESTS AND NOT BBOE_SANITIZE)
  add_test(NAME Package.ExampleConsumerBuildsAgainstTheInstallAndPlans
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Package.ExampleConsumerBuildsAgainstTheInstallAndPlans PROPERTIES
                       RUN_SERIAL TRUE TIMEOUT 600 LABELS end_to_end ENVIRONMENT "BBOE_CACHE_DIR=${PROJECT_BINARY_DIR}/bundle-cache")
endif()
