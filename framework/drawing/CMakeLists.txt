add_library(bboe_drawing INTERFACE)  # placeholder until its sources land
