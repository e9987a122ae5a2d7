# The 30 s arm of the official BBoE benchmark's adversarial keyhole experiment
# (github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc,
# trial_scripts/adversarial_unicycle_keyhole.py: run("BBoE (190-edge library)", make_bboe,
# seeds[:10], 30.0)). BBoE only, 10 trials at 30 s, configured as in official_keyhole.yaml, whose
# header gives the sources, the parameters and what is not reproduced.
# The official BBoE still stops at max_iter = 100 000 (100 001 passes of its loop). If the
# Python planner reaches that cap before 30 s, its "30 s" arm is really an iteration-capped arm.
# The log does not say whether it did. Only the time limit applies here; to mirror the cap, add
# `max_iterations: 100001` (it applies to every planner of the manifest).
name: official_keyhole_30s
scenarios:
  - {path: scenarios/official/keyhole.yaml, trials: 10}
planners:
  - {name: bboe, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: uniform, goal_steps_within: 3}}
  - {name: bboe_official, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: uniform, goal_steps_within: 3, reverse_propagation: integrated}}
  - {name: bboe_table, params: {N: 5, k_bias: 0.85, delta_hr: 7, gamma: 14, p_exploit: 0.8, sampling: uniform, goal_steps_within: 3}}
trials: 10
time_limit_s: 30
seed: 1
