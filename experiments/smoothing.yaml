# 20 BBoE solutions of every shipped scenario, each post-smoothed (`bboe smooth`, time scaling
# only): the runs table gains travel_time, travel_time_before/after, time_optimal_travel_time,
# path_length_before/after, the peak accelerations and smoothing_solve_time (the whole time
# scaling with its validation). smoothing_shortcut.yaml adds shortcuts. The fixed-input
# benchmark of the smoother itself is experiments/smoothing/bench_smoothing.py.
name: smoothing
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml, scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe}
trials: 20
time_limit_s: 60
seed: 1
smooth: true
