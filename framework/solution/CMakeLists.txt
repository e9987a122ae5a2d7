add_library(bboe_solution INTERFACE)  # placeholder until its sources land
