# OMPL's control planners next to BBoE and GBRRT on the four differential-drive worlds; needs a
# build with OMPL (BBOE_WITH_OMPL, the default when libompl-dev is installed).
name: ompl_peers
scenarios: [scenarios/easy.yaml, scenarios/medium.yaml, scenarios/hard.yaml, scenarios/very_hard.yaml]
planners:
  - {name: bboe, params: {k_bias: 0.85}}
  - {name: gbrrt}
  - {name: ompl.rrt}
  - {name: ompl.sst}
  - {name: ompl.kpiece1}
  - {name: ompl.pdst}
  - {name: ompl.est}
trials: 20
time_limit_s: 60
seed: 1
