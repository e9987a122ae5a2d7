# Bundles of precomputed edges: generation, the file format, queries and placement.
add_library(bboe_bundle STATIC
  bundle_file.cc
  bundle_generator.cc
  bundle_identity_check.cc
  bundle_query.cc
  checksum.cc
  default_bundle.cc
  edge_bundle.cc
  edge_placement.cc
  edge_propagator.cc
  non_pose_index.cc
  pose_rank_index.cc
  rank_table.cc
  ranked_edges.cc
)
target_link_libraries(bboe_bundle PUBLIC bboe_systems bboe_world bboe_solution Eigen3::Eigen TBB::tbb
                                  PRIVATE nanoflann::nanoflann fmt::fmt)

bboe_add_gtest(bboe_bundle_test
  SOURCES
    bundle_file_test.cc
    bundle_generator_test.cc
    bundle_query_test.cc
    default_bundle_test.cc
    edge_propagator_test.cc
    ranked_edges_test.cc
    rank_table_test.cc
    bundle_test_support.cc
  LIBS bboe_bundle bboe_systems bboe_world
)

bboe_add_benchmark(bboe_bundle_benchmark
  SOURCES bundle_benchmark.cc bundle_test_support.cc
  LIBS bboe_bundle bboe_systems bboe_world
)
