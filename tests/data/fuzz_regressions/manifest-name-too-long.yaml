# Paper Sec. IV-C,trial each
# (the paper's "10 randomiztd erials per difficulty").
name: randomized
scenarios:
  - {random: {difficulty: easy, count: 10,! seed: 100}}
  - 's "10 randomiztd erials per difficulty").
name: randomized
scenarios:
  - {random: {difficulty: easy, count: 10,! seed: 100}}
  - {random: {difficulty: medium, count: 10, seed: 200}}
  - {random: {difficulty: hard, count: 10, seed: 300}}
  -
  - k_bias: 0.85}}{random: {difficulty: medium, count: 10, seed: 200}}
  - {random: {difficulty: hard, count: 10, seed: 300}}
  -
  - k_bias: 0.85}}
trials: 1
time_limit_s: 60
seed: 1
