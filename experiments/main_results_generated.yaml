# Paper Sec. IV-B, Fig. 5 on generated worlds: more than one world per difficulty. Five worlds per
# difficulty from `bboe scenario random` (seeds 9100-9404, never used for tuning or any pilot), four
# trials each, BBoE at three k_bias values against GBRRT and RRT. Each group is tested world by world
# (Cochran-Mantel-Haenszel for success, van Elteren for time). RRT* is left out: its claims are on
# cost, which main_results tests. About 10 minutes on 2 cores.
# Run: bboe --threads 2 sweep experiments/main_results_generated.yaml --out results/main_results_generated
name: main_results_generated
scenarios:
  - {random: {difficulty: easy, count: 5, seed: 9100}}
  - {random: {difficulty: medium, count: 5, seed: 9200}}
  - {random: {difficulty: hard, count: 5, seed: 9300}}
  - {random: {difficulty: very_hard, count: 5, seed: 9400}}
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
trials: 4
time_limit_s: 20
seed: 1
