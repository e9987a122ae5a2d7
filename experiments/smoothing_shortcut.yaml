# smoothing.yaml with shortcuts before the time scaling (each trial's seed seeds them; 50 ms
# budget): shortcut_length records the path length after them.
name: smoothing_shortcut
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml, scenarios/unicycle.yaml, scenarios/car_with_trailer.yaml]
planners:
  - {name: bboe}
trials: 20
time_limit_s: 60
seed: 1
smooth: {shortcut: true, shortcut_time: 0.05}
