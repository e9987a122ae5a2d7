# The dynobench table's relaxed column: the same problems with the goal relaxed to dynobench's
# distance < 0.3 (experiments/scenarios/dynobench_relaxed/), the planners without the connection
# step. Up to 25 minutes on 2 cores.
# Run: bboe --threads 2 sweep experiments/dynobench_table_relaxed.yaml --out results/dynobench_table_relaxed
name: dynobench_table_relaxed
scenarios:
  - scenarios/dynobench_relaxed/unicycle1_v0_bugtrap_0.yaml
  - scenarios/dynobench_relaxed/unicycle1_v0_kink_0.yaml
  - scenarios/dynobench_relaxed/unicycle1_v0_parallelpark_0.yaml
  - scenarios/dynobench_relaxed/unicycle2_v0_bugtrap_0.yaml
  - scenarios/dynobench_relaxed/unicycle2_v0_kink_0.yaml
  - scenarios/dynobench_relaxed/unicycle2_v0_parallelpark_0.yaml
  - scenarios/dynobench_relaxed/car1_v0_bugtrap_0.yaml
  - scenarios/dynobench_relaxed/car1_v0_kink_0.yaml
  - scenarios/dynobench_relaxed/car1_v0_parallelpark_0.yaml
planners:
  - {name: bboe}
  - {name: gbrrt}
  - {name: rrt}
  - {name: sst}
  - {name: rrt_star}
  - {name: ompl.sst}
  - {name: ompl.kpiece1}
trials: 20
time_limit_s: 3
seed: 1
