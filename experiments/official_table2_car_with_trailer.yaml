# The car with trailer column of the official BBoE benchmark's Table II (RA-L 2026,
# github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc): its world
# (trial_scripts/compare_car_with_trailer.py), 50 trials, 5 s, our planners configured as that script configures
# theirs. Its parameters differ from the unicycle's, so it is a manifest of its own beside
# official_table2.yaml; paper/official_benchmark/ puts all columns side by side.
#
# BBoE: theta 0.1 over the scaled kinodynamic components (the model's near_scales), N = 5,
# k_bias = 0.85, delta_hr = 10, gamma = 8, k_exploit = 0.7; GBRRT and RRT: 7 random controls and
# durations per expansion (N_B); RRT goal bias 0.05; BoE goal bias 0.05. Every bundle planner
# uses the model's default bundle, 50 000 random edges (the official fixed half of 100 000).
# Not reproduced: the official delta_reach (treaded: 1.0), which leaves reverse nodes already
# reached by the forward tree out of exploitation.
# The official code's own choices, as its classes make them (issue 26): every sampling planner
# draws free positions at rest (sampling: free_at_rest, get_random_point) and tests the goal
# along a motion that ends within 3.0 of it (goal_steps_within: 3, self.threshold); GBRRT's
# random step tries one propagation (random_propagations: 1); GBRRT-EB draws each node's
# untried edges (untried_edges: 3000); bboe_official integrates its reverse edges backward
# (reverse_propagation: integrated). `bboe` keeps the paper's reverse tree. Not reproduced: the
# official bundle's 10 % of speeds at their bounds (G).
name: official_table2_car_with_trailer
scenarios:
  - scenarios/official/car_with_trailer.yaml
planners:
  - {name: bboe, params: {N: 5, k_bias: 0.85, theta: 0.1, delta_hr: 10, gamma: 8, p_exploit: 0.7, sampling: free_at_rest, goal_steps_within: 3}}
  # The authors' planner: tried-edge marks, single pops, their reverse tree, integrated backward.
  - {name: bboe_official, params: {N: 5, k_bias: 0.85, theta: 0.1, delta_hr: 10, gamma: 8, p_exploit: 0.7, sampling: free_at_rest, goal_steps_within: 3, reverse_propagation: integrated}}
  - {name: gbrrt, params: {propagations: 7, delta_hr: 10, gamma: 8, p_exploit: 0.7, random_propagations: 1, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: gbrrt_eb, params: {propagations: 7, theta: 0.1, delta_hr: 10, gamma: 8, p_exploit: 0.7, random_propagations: 1, untried_edges: 3000, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: rrt, params: {propagations: 7, goal_bias: 0.05, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: sst, params: {propagations: 7, goal_bias: 0.05, selection_radius: 5.0, pruning_radius: 0.5, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: boe, params: {goal_bias: 0.05, theta: 0.1, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: boe_official, params: {goal_select: 0.05, witness_radius: 1.0, theta: 0.1}}
  - {name: db_rrt, params: {goal_bias: 0.05, theta: 0.1, min_spacing: 0.4, sampling: free_at_rest, goal_steps_within: 3}}
  # Db-RRT-C: delta_disc 0.4 (the script's); the seam closed by db_rrt_c's steer and re-checked.
  - {name: db_rrt_c, params: {goal_bias: 0.05, theta: 0.1, delta_disc: 0.4, sampling: free_at_rest}}
  - {name: ompl.rrt}
trials: 50
time_limit_s: 5
seed: 1
