add_library(bboe_experiments INTERFACE)  # placeholder until the experiments land (issue 6)
