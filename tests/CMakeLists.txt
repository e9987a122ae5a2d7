# End-to-end tests of the bboe executable: they run it as a child process, as a user would.
if(BBOE_BUILD_TESTS)
  bboe_add_gtest(sweep_end_to_end_test
    SOURCES sweep_end_to_end_test.cc child_process.cc
    LIBS SQLite::SQLite3 fmt::fmt)
  target_compile_definitions(sweep_end_to_end_test PRIVATE BBOE_EXECUTABLE="$<TARGET_FILE:bboe>")
  add_dependencies(sweep_end_to_end_test bboe)
  if(BBOE_HAVE_OMPL)
    target_compile_definitions(sweep_end_to_end_test PRIVATE BBOE_HAVE_OMPL=1)
  endif()
endif()
