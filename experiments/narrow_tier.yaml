# The narrow tier: scenes that separate planners where the shipped ones saturate at 100 %.
# Passages of 1.32-1.4x the robot's width (narrow_gap, narrow_zigzag), a bug trap with a narrow
# mouth facing away from the goal, and a long corridor with a dead end pointing at the goal; all
# this project's own scenes (experiments/scenarios/narrow/). Budget and trials were fixed before
# any run: 2 s, near the slowest planner's single-seed time on narrow_zigzag (bboe 2.2 s, seed 1).
# About 12 minutes on 2 cores. Run: bboe --threads 2 sweep experiments/narrow_tier.yaml --out results/narrow_tier
name: narrow_tier
scenarios: [scenarios/narrow/narrow_gap.yaml, scenarios/narrow/narrow_zigzag.yaml, scenarios/narrow/bug_trap.yaml,
            scenarios/narrow/dead_end_corridor.yaml]
planners:
  - {name: bboe, params: {k_bias: [0.75, 0.85, 0.95]}}
  - {name: gbrrt}
  - {name: rrt}
  - {name: rrt_star}
  - {name: sst}
  - {name: ompl.sst}
  - {name: ompl.kpiece1}
trials: 20
time_limit_s: 2
seed: 1
