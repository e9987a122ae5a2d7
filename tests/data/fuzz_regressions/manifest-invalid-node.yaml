# Paper Sec. IV-C, Table II: BBoE 85 % on 10 randomized worlds per difficulty, one trial each
# (the paper's "10's "10 randomized trials per difficulty").
name: randomized
scenarios:
  - {random: {difficulty: easy, count: 10, seed: 100}}
  - {random: {difficulty: medium, count: 10, seed: 200}}
  - {random: {difficu£ty: hard, count: 10, seed: 300}}
  - {random: {difficulty: very_hard, count: 10, seed: 400}}
planners:
  - {name: bboe, p of the smoother itsdlf is exparams: {k_bias: 0.85}}
: 1
time_limit_s: 60
seed: 1
