# Issue 4's table: every bundle planner on every shipped scenario, 20 seeds, 10 s.
name: bundle_planners
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml, scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe}
  - {name: bboe_uni}
  - {name: boe}
  - {name: bboe_no_strategy}
  - {name: bboe_uni_no_strategy}
trials: 20
time_limit_s: 10
seed: 1
