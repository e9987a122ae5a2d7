# The official BBoE benchmark (RA-L 2026, github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE,
# MIT, commit 9dfbbbc): the columns of its Table II that run here, with our planners configured
# as its scripts configure theirs. Published numbers: experiments/official/published_results.yaml;
# side by side: paper/official_benchmark.md (experiments/official/side_by_side.py).
#
# Worlds: the fixed 100 m unicycle world (trial_scripts/compare_unicycle.py), 50 trials, and the
# four curated tiers, 10 worlds each (experiments/official/generate_tiers.py), 5 trials per world:
# 50 per tier, as the official 50 trials cycle through 10 worlds. 5 s per trial, as published.
# Every planner uses official_unicycle's action set: its 190 maneuvers of 1 s are the default
# bundle (the official eb_unicycle_discrete_190 library), and the Monte-Carlo planners draw
# their controls from them with a fixed 1 s duration (the official *-MC variants).
#
# Parameters from the official README's table and scripts (unicycle row): BBoE N = 5,
# k_bias = 0.85, delta_hr = 7, gamma = 14, k_exploit = 0.8 (theta: every edge is near, as here
# for a pose-only system); GBRRT-MC 40 extension trials (`propagations`, swept 10/20/40 to show
# its effect) with the same delta_hr, gamma and k_exploit; RRT-MC 40 trials, goal bias 0.05;
# BoE goal bias 0.05. The -EB variants take (control, duration) from random bundle edges. The
# official iteration caps (10 000 per tier trial, 100 000 for BoE and on the fixed world) bind
# only for its Db-RRT planners; db_rrt and db_rrt_c run under the 5 s budget alone (db_rrt_c
# closes Db-RRT-C's seam, so its success counts only paths that validate).
#
# The official code's own choices (issue 26; paper/official_benchmark/README.md): every sampling
# planner draws free positions (sampling: free_at_rest; the yaw it sets to 0 weighs nothing in
# official_unicycle's distance) and tests the goal along a motion that ends within 3.0 of it
# (goal_steps_within: 3); GBRRT's random step tries one propagation (random_propagations: 1);
# GBRRT-EB draws each node's untried edges (untried_edges: 3000); bboe_official integrates its
# reverse edges backward (reverse_propagation: integrated).
name: official_table2
scenarios:
  - {path: scenarios/official/unicycle.yaml, trials: 50}
  - scenarios/official/tiers/easy_860.yaml
  - scenarios/official/tiers/easy_6265.yaml
  - scenarios/official/tiers/easy_15795.yaml
  - scenarios/official/tiers/easy_37194.yaml
  - scenarios/official/tiers/easy_44131.yaml
  - scenarios/official/tiers/easy_54886.yaml
  - scenarios/official/tiers/easy_60263.yaml
  - scenarios/official/tiers/easy_76820.yaml
  - scenarios/official/tiers/easy_82386.yaml
  - scenarios/official/tiers/easy_87498.yaml
  - scenarios/official/tiers/medium_1861.yaml
  - scenarios/official/tiers/medium_7265.yaml
  - scenarios/official/tiers/medium_16795.yaml
  - scenarios/official/tiers/medium_38194.yaml
  - scenarios/official/tiers/medium_45131.yaml
  - scenarios/official/tiers/medium_55886.yaml
  - scenarios/official/tiers/medium_61265.yaml
  - scenarios/official/tiers/medium_77820.yaml
  - scenarios/official/tiers/medium_83386.yaml
  - scenarios/official/tiers/medium_88499.yaml
  - scenarios/official/tiers/hard_2860.yaml
  - scenarios/official/tiers/hard_8265.yaml
  - scenarios/official/tiers/hard_17797.yaml
  - scenarios/official/tiers/hard_39196.yaml
  - scenarios/official/tiers/hard_46131.yaml
  - scenarios/official/tiers/hard_56886.yaml
  - scenarios/official/tiers/hard_62263.yaml
  - scenarios/official/tiers/hard_78820.yaml
  - scenarios/official/tiers/hard_84387.yaml
  - scenarios/official/tiers/hard_89498.yaml
  - scenarios/official/tiers/very_hard_3862.yaml
  - scenarios/official/tiers/very_hard_9266.yaml
  - scenarios/official/tiers/very_hard_18795.yaml
  - scenarios/official/tiers/very_hard_40194.yaml
  - scenarios/official/tiers/very_hard_47131.yaml
  - scenarios/official/tiers/very_hard_57886.yaml
  - scenarios/official/tiers/very_hard_63263.yaml
  - scenarios/official/tiers/very_hard_79820.yaml
  - scenarios/official/tiers/very_hard_85390.yaml
  - scenarios/official/tiers/very_hard_90499.yaml
planners:
  - {name: bboe, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: free_at_rest, goal_steps_within: 3}}
  # The authors' planner: tried-edge marks, single pops, their reverse tree, integrated backward.
  - {name: bboe_official, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: free_at_rest, goal_steps_within: 3, reverse_propagation: integrated}}
  - {name: bboe_table, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: gbrrt, params: {propagations: [10, 20, 40], delta_hr: 7, gamma: 14, p_exploit: 0.8, random_propagations: 1, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: gbrrt_eb, params: {propagations: 40, delta_hr: 7, gamma: 14, p_exploit: 0.8, random_propagations: 1, untried_edges: 3000, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: rrt, params: {propagations: 40, goal_bias: 0.05, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: rrt_eb, params: {propagations: 40, goal_bias: 0.05, sampling: free_at_rest, goal_steps_within: 3}}
  # SST: best-near radius 5 m (the scripts' best_near_radius), witness radius 0.5 m (its default).
  - {name: sst, params: {propagations: 40, goal_bias: 0.05, selection_radius: 5.0, pruning_radius: 0.5, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: sst_eb, params: {propagations: 40, goal_bias: 0.05, selection_radius: 5.0, pruning_radius: 0.5, sampling: free_at_rest, goal_steps_within: 3}}
  - {name: boe, params: {goal_bias: 0.05, sampling: free_at_rest, goal_steps_within: 3}}
  # The official BoE (best-first): witness radius 0.5 m on the tiers, 2.0 m on the fixed world.
  - {name: boe_official, params: {goal_select: 0.05, witness_radius: [0.5, 2.0]}}
  # Db-RRT-F: delta_disc 1.0 m, the minimum spacing between nodes.
  - {name: db_rrt, params: {goal_bias: 0.05, min_spacing: 1.0, sampling: free_at_rest, goal_steps_within: 3}}
  # Db-RRT-C: delta_disc 1.0 (compare_difficulty_curated.py); the seam closed by db_rrt_c's steer and re-checked.
  - {name: db_rrt_c, params: {goal_bias: 0.05, delta_disc: 1.0, sampling: free_at_rest}}
  # Outside peer, not in the official table: OMPL samples continuous controls, not the action set.
  - {name: ompl.rrt}
trials: 5
time_limit_s: 5
seed: 1
