# dynobench's car1_v0/parallelpark_0.yaml (tests/data/dynobench/envs, unchanged above the last line) with a
# relaxed goal: dynobench's whole-state distance below 0.3, ten times its own 3e-2.
name: car-parallel-relaxed
environment:
  min: [0.0, -0.5]
  max: [3.5, 2.5]
  obstacles:
    - type: box
      center: [0.7, 0.2]
      size: [0.5, 0.25]
    - type: box
      center: [2.7, 0.2]
      size: [0.5, 0.25]
robots:
  - type: car1_v0
    start: [0.7, 0.6, 0, 0] # x,y,theta0,theta1
    goal: [1.9, 0.2, 0, 0] # x,y,theta0,theta1
goal_tolerance: {dynobench: 0.3}
