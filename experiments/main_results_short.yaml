# main_results at a budget scaled to this implementation's speed: 0.3 s, near the planners'
# median times here (0.02-0.2 s at 20 s), so success rates separate where 20 s saturates them.
# Fixed before any run. About 2 minutes on 2 cores.
# Run: bboe --threads 2 sweep experiments/main_results_short.yaml --out results/main_results_short
name: main_results_short
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star, params: {continue_after_first: true}}
trials: 20
time_limit_s: 0.3
seed: 1
