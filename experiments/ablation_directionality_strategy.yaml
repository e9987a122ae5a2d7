# Paper Sec. IV-C, Fig. 7: directionality and the edge-selection strategy. bboe_uni keeps the
# strategy on one forward tree; the no_strategy variants evaluate K = 100 random near edges. GBRRT and
# RRT are here so that the unidirectional claim compares arms of one sweep (the same budget and load).
name: ablation_directionality_strategy
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: bboe_uni, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: bboe_no_strategy}
  - {name: bboe_uni_no_strategy}
  - {name: gbrrt}
  - {name: rrt}
trials: 20
time_limit_s: 60
seed: 1
