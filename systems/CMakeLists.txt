add_library(bboe_systems INTERFACE)  # placeholder until its sources land
