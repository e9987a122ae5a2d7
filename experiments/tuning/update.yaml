# bboe's two queue updates against gbrrt over the 30 generated worlds, 5 trials (experiments/tuning/make_worlds.sh first).
# Run: bboe --threads 1 sweep experiments/tuning/update.yaml --out results/tuning_update && /usr/bin/python3 experiments/tuning/compare_arms.py results/tuning_update/results.db
name: tuning_update
scenarios: [worlds/car_vh_1.yaml, worlds/car_vh_10.yaml, worlds/car_vh_2.yaml, worlds/car_vh_3.yaml, worlds/car_vh_4.yaml, worlds/car_vh_5.yaml, worlds/car_vh_6.yaml, worlds/car_vh_7.yaml, worlds/car_vh_8.yaml, worlds/car_vh_9.yaml, worlds/dd_vh_1.yaml, worlds/dd_vh_10.yaml, worlds/dd_vh_2.yaml, worlds/dd_vh_3.yaml, worlds/dd_vh_4.yaml, worlds/dd_vh_5.yaml, worlds/dd_vh_6.yaml, worlds/dd_vh_7.yaml, worlds/dd_vh_8.yaml, worlds/dd_vh_9.yaml, worlds/uni_hard_1.yaml, worlds/uni_hard_10.yaml, worlds/uni_hard_2.yaml, worlds/uni_hard_3.yaml, worlds/uni_hard_4.yaml, worlds/uni_hard_5.yaml, worlds/uni_hard_6.yaml, worlds/uni_hard_7.yaml, worlds/uni_hard_8.yaml, worlds/uni_hard_9.yaml]
planners:
  - {name: bboe}
  - {name: bboe, params: {queue_update: radius}}
  - {name: gbrrt}
trials: 5
time_limit_s: 10
seed: 41
