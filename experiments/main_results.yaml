# Paper Sec. IV-B, Fig. 5: BBoE at three k_bias values against GBRRT, RRT and RRT* on the four
# differential-drive worlds, 20 trials each. The paper gave 500 s per trial in Python; 60 s
# of C++ is ample here. Run: bboe sweep experiments/main_results.yaml --out results/main_results
name: main_results
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star}
trials: 20
time_limit_s: 60
seed: 1
