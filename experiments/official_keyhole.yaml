# The official BBoE benchmark's adversarial keyhole experiment (RA-L 2026 rebuttal, "R2: failure
# cases"; github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc,
# trial_scripts/adversarial_unicycle_keyhole.py, make_bboe / make_rrt_cont / run), with our
# planners configured as that script configures its own. Published result:
# benchmark_logs/adversarial_keyhole.log (transcribed in experiments/official/published_results.yaml, keyhole).
#
# World: scenarios/official/keyhole.yaml, the script's one fixed world (no randomized worlds). The script runs three
# arms: BBoE, 50 trials at 5 s; BBoE, the first 10 of those seeds at 30 s; its continuous-control
# RRT-MC, 50 trials at 5 s. One manifest has one time limit, so this one holds the two 5 s arms
# and official_keyhole_30s.yaml the 30 s arm. The seeds are ours (seed 1, hashed per trial);
# the official ones are np.random.default_rng(12345).integers(0, 100000, 50), not reproduced.
# Warm-up: the script first runs each planner once at 0.3 s (seed 1) to JIT-compile numba. It is
# not timed or counted; nothing here needs it.
#
# Parameters (make_bboe): BBoE N = 5, k_bias = 0.85, delta_hr = 7, gamma = 14, k_exploit = 0.8,
# theta = pi (every edge is near: a pose-only system), goal_bias 0, the 190-edge library
# eb_unicycle_discrete_190 (our default bundle of official_unicycle). These are the fixed-unicycle
# column's values (compare_unicycle.py). The Monte-Carlo RRT (make_rrt_cont): 40 extension
# trials, goal bias 0.05. The official classes' own choices, as in official_table2.yaml: a forward
# motion ending within 3.0 of the goal is cut at its first step inside (goal_steps_within: 3), and
# bboe_official integrates its reverse edges backward (reverse_propagation: integrated).
# One change from official_table2.yaml: sampling is `uniform`, not `free_at_rest`. With the
# obstacle buffer off, the official get_random_point accepts every point: its rectangle test is
# a strict `d^2 < 0`. Its targets are therefore uniform over the whole square, obstacles included.
# The yaw that `uniform` also draws weighs nothing in official_unicycle's distance.
#
# Not reproducible here:
# - The continuous-control RRT ("RRT-MC continuous controls", 2/50 published). It draws
#   v ~ U[-5, 5], w ~ U[-pi/2, pi/2] and a duration ~ U[0.1, 1.0] s rounded to 0.1 s
#   (use_fixed_sampling_time=False), 40 per expansion. Our `rrt` takes its controls from the
#   model's action set: on official_unicycle that is the 190 maneuvers at a fixed 1 s, which is
#   the fixed world's discrete RRT-MC, not this one. The continuous draw, with durations of 1 to
#   10 steps, would need an official_unicycle model with `action_grid: ~` and
#   `edge_duration_steps: [1, 10]`, and no scenario or manifest key selects a model file. So `rrt`
#   below is the discrete control arm, and `ompl.rrt` the nearest continuous stand-in: OMPL's
#   controls, uniform in the same bounds, at the model's fixed 1 s, one control per expansion,
#   not the best of 40.
# - The hand-built continuous reference trajectory ("valid: True"). It is not a planner. Its
#   whole-step version passes `bboe validate` on keyhole.yaml (checked once by hand, not shipped).
# - The iteration caps, BBoE 100 000 (100 001 passes of its loop) and RRT 1 000 000. Only the
#   time limit applies here, as in official_table2.yaml.
# - Path cost and per-trial times: the script logs neither (successes and a mean time only).
name: official_keyhole
scenarios:
  - {path: scenarios/official/keyhole.yaml, trials: 50}
planners:
  # The official BBoE row (as in official_table2.yaml): the paper's planner, the authors' code's choices, and the rank-table variant.
  - {name: bboe, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: uniform, goal_steps_within: 3}}
  - {name: bboe_official, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: uniform, goal_steps_within: 3, reverse_propagation: integrated}}
  - {name: bboe_table, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: uniform, goal_steps_within: 3}}
  # The script's RRT parameters, but with discrete controls: the fixed world's RRT-MC, not the keyhole's continuous RRT (header).
  - {name: rrt, params: {propagations: 40, goal_bias: 0.05, sampling: uniform, goal_steps_within: 3}}
  # The continuous-control stand-in: OMPL's control RRT, continuous controls, 1 s durations, goal bias 0.05 (its default).
  - {name: ompl.rrt, params: {goal_bias: 0.05}}
trials: 50
time_limit_s: 5
seed: 1
