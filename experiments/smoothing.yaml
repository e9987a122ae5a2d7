# Issue 7's measurement: 20 BBoE solutions of every shipped scenario, each time-scaled by
# `bboe smooth` (smooth: true); the runs table gains the before/after and Ceres-time columns.
name: smoothing
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml, scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe}
trials: 20
time_limit_s: 60
seed: 1
smooth: true
