# BBoE as the paper writes it against bboe_directed (random forward expansions through
# beta_biased toward the sample), bboe_table (beta_biased from rank tables; both in
# docs/design-notes.md) and the two fastest baselines.
name: beyond_paper
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml, scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe}
  - {name: bboe_directed}
  - {name: bboe_table}
  - {name: gbrrt}
  - {name: rrt}
trials: 20
time_limit_s: 60
seed: 1
