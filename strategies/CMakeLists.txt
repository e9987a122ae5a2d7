add_library(bboe_strategies INTERFACE)  # placeholder until the planners land (issue 4)
