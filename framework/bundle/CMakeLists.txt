add_library(bboe_bundle INTERFACE)  # placeholder until its sources land
