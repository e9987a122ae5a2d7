# Paper Sec. IV-C, Table I: the skip N of beta_biased, BBoE at k_bias 0.85.
name: ablation_n
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe, params: {k_bias: 0.85, N: [100, 500, 1000]}}
trials: 20
time_limit_s: 60
seed: 1
