# dynobench's unicycle1_v0/parallelpark_0.yaml (tests/data/dynobench/envs, unchanged above the last line) with a
# relaxed goal: dynobench's whole-state distance below 0.3, ten times its own 3e-2.
name: unicycle1_v0-park-relaxed
environment:
  min: [0.0, 0.0]
  max: [3.0, 1.2]
  obstacles:
    - type: box
      center: [0.3, 0.3]
      size: [0.5, 0.25]
    - type: box
      center: [1.1, 0.3]
      size: [0.5, 0.25]
    - type: box
      center: [2.7, 0.3]
      size: [0.5, 0.25]
robots:
  - type: unicycle1_v0
    start: [0.7, 0.8, 0] # x,y,theta
    goal: [1.9, 0.3, 0] # x,y,theta
goal_tolerance: {dynobench: 0.3}
