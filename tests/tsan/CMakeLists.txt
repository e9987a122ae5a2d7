# ThreadSanitizer probes of parallelFor, built and run by the tsan preset only.
add_executable(parallel_for_probe parallel_for_probe.cc)
target_link_libraries(parallel_for_probe PRIVATE TBB::tbb)
add_test(NAME Tsan.OrderedLoopBodiesAreNotReported COMMAND parallel_for_probe ordered)
# Passes when TSan reports the race in the probe's own loop body, suppressions applied.
add_test(NAME Tsan.ARaceInALoopBodyIsReported COMMAND parallel_for_probe race)
set_tests_properties(Tsan.ARaceInALoopBodyIsReported PROPERTIES PASS_REGULAR_EXPRESSION "ThreadSanitizer: data race .*parallel_for_probe.cc")
