add_library(bboe_world INTERFACE)  # placeholder until its sources land
