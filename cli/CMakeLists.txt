# The `bboe` command line: one file per subcommand group; main.cc stays thin.
add_library(bboe_cli STATIC
  cli_app.cc
  cli_list.cc
  cli_scenario.cc
  cli_validate.cc
  cli_bundle.cc
  cli_plan.cc
  cli_bench.cc
  cli_smooth.cc
  cli_experiments.cc
  cli_cluster.cc
  cli_dynobench.cc
  planner_arguments.cc
)
target_link_libraries(bboe_cli PUBLIC bboe_api bboe_framework bboe_systems bboe_strategies bboe_experiments CLI11::CLI11 fmt::fmt TBB::tbb)
