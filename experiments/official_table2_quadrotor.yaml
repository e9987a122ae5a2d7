# The quadrotor column of the official BBoE benchmark's Table II (RA-L 2026,
# github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc): its 3-D world
# (trial_scripts/compare_quadrotor_narrow.py), 50 trials, 5 s, our planners configured as that
# script configures its seven; paper/official_benchmark/ puts every column side by side.
#
# The official metric is the unweighted 6-D distance (the model's distance_weights), the
# bundle 100 000 edges (the model's default), and every sampling planner draws free positions
# with uniform velocities (sampling: free, get_random_point) and tests the goal along a motion
# that ends within 3.0 of it (goal_steps_within: 3, self.threshold).
# - BBoE: theta 0.05 over the start velocity, N = 1, k_bias = 0.85, delta_hr = 6, gamma = 6,
#   k_exploit = 0.95. With N = 1, beta_biased and beta_random are the same list, so k_bias has
#   no effect, in their code and in ours. bboe_official: tried-edge marks, single pops, and its
#   reverse tree: M = |near| / 5 random untried edges integrated backward, the closest kept.
# - GBRRT, RRT and SST: 7 random controls and durations per expansion; GBRRT's random step 1,
#   delta_hr 6, gamma 6, k_exploit 0.95; RRT and SST goal bias 0.05; SST BestNear 5.0, witnesses 0.5.
# - Db-RRT-F (db_rrt) and Db-RRT-C: theta 0.1, delta_disc 1.0, goal bias 0.05; BoE: theta 0.1,
#   goal bias 0.05 (boe_official: goal_select 0.05, witnesses 1.0).
# Not reproduced: Db-RRT-C's unrepaired seam (db_rrt_c closes it, so its success counts only
# closed seams); the cap of 1000 near edges per node of Db-RRT and BoE (at theta 0.1 a node has
# about 300); the Monte-Carlo durations, uniform over 1-10 steps here and round(U(0.1, 1.0), 1)
# there (half the weight at 0.1 and 1.0 s).
name: official_table2_quadrotor
scenarios:
  - scenarios/official/quadrotor_narrow.yaml
planners:
  - {name: bboe, params: {N: 1, k_bias: 0.85, theta: 0.05, delta_hr: 6, gamma: 6, p_exploit: 0.95, sampling: free, goal_steps_within: 3}}
  - {name: bboe_official, params: {N: 1, k_bias: 0.85, theta: 0.05, delta_hr: 6, gamma: 6, p_exploit: 0.95, sampling: free, goal_steps_within: 3, reverse_propagation: integrated}}
  - {name: gbrrt, params: {propagations: 7, delta_hr: 6, gamma: 6, p_exploit: 0.95, random_propagations: 1, sampling: free, goal_steps_within: 3}}
  - {name: rrt, params: {propagations: 7, goal_bias: 0.05, sampling: free, goal_steps_within: 3}}
  - {name: sst, params: {propagations: 7, goal_bias: 0.05, selection_radius: 5.0, pruning_radius: 0.5, sampling: free, goal_steps_within: 3}}
  - {name: boe, params: {goal_bias: 0.05, theta: 0.1, sampling: free, goal_steps_within: 3}}
  - {name: boe_official, params: {goal_select: 0.05, witness_radius: 1.0, theta: 0.1}}
  - {name: db_rrt, params: {goal_bias: 0.05, theta: 0.1, min_spacing: 1.0, sampling: free, goal_steps_within: 3}}
  - {name: db_rrt_c, params: {goal_bias: 0.05, theta: 0.1, delta_disc: 1.0, sampling: free}}
  - {name: ompl.rrt}
trials: 50
time_limit_s: 5
seed: 1
