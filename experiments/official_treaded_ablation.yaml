# Which of the official code's choices moves the treaded column's BBoE/GBRRT ratio (issue 26)?
# The treaded column's configuration (official_table2_treaded.yaml) with each choice switched
# on alone and together, in one factorial sweep:
#   B random_propagations: 1  GBRRT's random step tries one propagation (gbrrt.py plan_path)
#   C sampling: free_at_rest  targets are free positions at rest (get_random_point)
#   D goal_steps_within: 3    motions ending within 3.0 of the goal are tested step by step
#   E reverse_propagation: integrated  reverse edges integrated backward from the node (BBoE)
# (A, the authors' queue, is the default since issue 25; G, the bundle's starts at the speed
# bounds, is the model's: on in every arm since it landed.) The ratios come from
# experiments/official/treaded_ablation.py; paper/official_benchmark/README.md has the table.
name: official_treaded_ablation
scenarios:
  - scenarios/official/treaded.yaml
planners:
  - name: bboe
    params: {N: 5, k_bias: 0.85, theta: 0.1, delta_hr: 8, gamma: 7, p_exploit: 0.7, delta_reach: 1.0,
             sampling: [uniform, free_at_rest], goal_steps_within: [0, 3], reverse_propagation: [placed, integrated]}
  - name: bboe_official
    params: {N: 5, k_bias: 0.85, theta: 0.1, delta_hr: 8, gamma: 7, p_exploit: 0.7, delta_reach: 1.0,
             sampling: [uniform, free_at_rest], goal_steps_within: [0, 3], reverse_propagation: [placed, integrated]}
  - name: gbrrt
    params: {propagations: 7, delta_hr: 8, gamma: 7, p_exploit: 0.7, delta_reach: 1.0,
             random_propagations: [0, 1], sampling: [uniform, free_at_rest], goal_steps_within: [0, 3]}
trials: 50
time_limit_s: 5
seed: 1
