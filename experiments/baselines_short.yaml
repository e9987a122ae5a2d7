# Every planner beside BBoE on the four diff_drive scenarios at a short budget (5 trials, 5 s):
# the closing-note comparison of issue 5 that fits a session. The paper-budget version is main_results.yaml.
name: baselines_short
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star}
  - {name: ompl.rrt}
  - {name: ompl.sst}
  - {name: ompl.kpiece1}
  - {name: ompl.est}
trials: 5
time_limit_s: 5
seed: 1
