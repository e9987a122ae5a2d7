# The dynobench table (paper/dynobench_table.md): dynobench's nine problems (tests/data/dynobench)
# under dynobench's own goal test (whole-state distance < 3e-2) and dynamics (Euler at dt), every
# planner family here with and without the labelled goal-connection step (+connect), 20 seeds,
# 3 s each. iDb-A*'s reference costs and times are in tests/data/dynobench/reference_solutions.csv.
# Up to 50 minutes on 2 cores. Run: bboe --threads 2 sweep experiments/dynobench_table.yaml --out results/dynobench_table
name: dynobench_table
scenarios:
  - {path: ../tests/data/dynobench/envs/unicycle1_v0/bugtrap_0.yaml, label: unicycle1_v0_bugtrap_0}
  - {path: ../tests/data/dynobench/envs/unicycle1_v0/kink_0.yaml, label: unicycle1_v0_kink_0}
  - {path: ../tests/data/dynobench/envs/unicycle1_v0/parallelpark_0.yaml, label: unicycle1_v0_parallelpark_0}
  - {path: ../tests/data/dynobench/envs/unicycle2_v0/bugtrap_0.yaml, label: unicycle2_v0_bugtrap_0}
  - {path: ../tests/data/dynobench/envs/unicycle2_v0/kink_0.yaml, label: unicycle2_v0_kink_0}
  - {path: ../tests/data/dynobench/envs/unicycle2_v0/parallelpark_0.yaml, label: unicycle2_v0_parallelpark_0}
  - {path: ../tests/data/dynobench/envs/car1_v0/bugtrap_0.yaml, label: car1_v0_bugtrap_0}
  - {path: ../tests/data/dynobench/envs/car1_v0/kink_0.yaml, label: car1_v0_kink_0}
  - {path: ../tests/data/dynobench/envs/car1_v0/parallelpark_0.yaml, label: car1_v0_parallelpark_0}
planners:
  - {name: bboe}
  - {name: bboe+connect}
  - {name: gbrrt}
  - {name: gbrrt+connect}
  - {name: rrt}
  - {name: rrt+connect}
  - {name: sst}
  - {name: sst+connect}
  - {name: rrt_star}
  - {name: ompl.sst}
  - {name: ompl.kpiece1}
trials: 20
time_limit_s: 3
seed: 1
