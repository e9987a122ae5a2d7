add_library(bboe_validation INTERFACE)  # placeholder until its sources land
