# Paper Sec. IV-B, Fig. 6: the second-order unicycle and the car with trailer (GBRRT paper, Table 1).
name: unicycle_car
scenarios: [scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star}
trials: 20
time_limit_s: 60
seed: 1
