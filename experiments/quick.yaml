# The main results at a short budget (2 s, 3 trials): the README's first run, minutes on 2 cores.
# Run: bboe sweep experiments/quick.yaml --out results/quick && bboe report results/quick --out report/quick
name: quick
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star}
trials: 3
time_limit_s: 2
seed: 1
