# Experiments: manifests, parallel sweeps into an OMPL-schema SQLite database, OMPL log export
# and the report (experiments/report/report.py, run with the system Python).
add_library(bboe_experiments STATIC
  manifest.cc
  trial_plan.cc
  trial_runner.cc
  child_process_trial.cc
  process_runner.cc
  sqlite_handle.cc
  results_db.cc
  sweep_progress.cc
  sweep.cc
  shard_plan.cc
  shard_merge.cc
  slurm_job.cc
  ompl_log_export.cc
  report_runner.cc
)
target_link_libraries(bboe_experiments PUBLIC bboe_strategies bboe_planning bboe_scenario bboe_validation bboe_solution bboe_bundle bboe_smoothing
                                              yaml-cpp SQLite::SQLite3 TBB::tbb fmt::fmt nlohmann_json::nlohmann_json)
# The report is run from the source tree, where its sibling modules and the manifests live.
target_compile_definitions(bboe_experiments PRIVATE BBOE_REPORT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/report/report.py")

bboe_add_gtest(bboe_experiments_test
  SOURCES manifest_test.cc trial_plan_test.cc shard_plan_test.cc
  LIBS bboe_experiments)

# The official BBoE benchmark's worlds: our generator against the transcribed golden world and
# the committed tier files (numpy from Debian's python3-numpy, hence the system interpreter).
add_test(NAME OfficialTiers.GeneratorMatchesTheGoldenWorldAndTheCommittedFiles
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/official/generate_tiers_test.py)
add_test(NAME OfficialBenchmark.SideBySideTableFromRuns
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/official/side_by_side_test.py)
# The claims check and the report's data layer (scipy and pytest from Debian's packages).
add_test(NAME Smoothing.PathLowerBound
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/smoothing/path_lower_bound_test.py)
add_test(NAME Report.ClaimsVerdictsAndResultsData
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/report/report_test.py)
# Every shipped report under paper/ regenerates byte for byte from the committed raw data.
add_test(NAME Report.ShippedReportsRegenerateFromTheRawData
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/shipped_reports.py check)
