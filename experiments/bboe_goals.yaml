# Issue 4's goal table for BBoE: every shipped scenario, 20 seeds, 10 s budget.
# Run: bboe --threads 2 sweep experiments/bboe_goals.yaml --out results/bboe_goals && bboe report results/bboe_goals --out report/bboe_goals
name: bboe_goals
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml, scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe}
trials: 20
time_limit_s: 10
seed: 1
