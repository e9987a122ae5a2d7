# Paper Sec. IV-B, Fig. 5: BBoE at three k_bias values against GBRRT, RRT and RRT* on the four
# differential-drive worlds (this project's own scenes, not the paper's), 20 trials each. The
# paper gave 500 s per trial in Python; here 20 s, about 100x the slowest planner's median.
# RRT* is anytime, as its paper runs it: it improves its path until the budget ends, and its
# first and final costs are recorded (time_to_first_solution and cost; the progress table
# holds its cost over time). About 15 minutes on 2 cores, almost all of it RRT*'s budget.
# Run: bboe --threads 2 sweep experiments/main_results.yaml --out results/main_results
name: main_results
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star, params: {continue_after_first: true}}
trials: 20
time_limit_s: 20
seed: 1
