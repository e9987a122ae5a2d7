add_library(bboe_scenario INTERFACE)  # placeholder until its sources land
