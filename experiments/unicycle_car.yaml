# Paper Sec. IV-B, Fig. 6: the second-order unicycle (stopping at rest) and the car with trailer,
# this project's own scenes. RRT* anytime as in main_results; 20 s per trial. About 8 minutes.
name: unicycle_car
scenarios: [scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star, params: {continue_after_first: true}}
trials: 20
time_limit_s: 20
seed: 1
