# Narrow tier: a long corridor with a dead end. From the start, a 7 m corridor 0.35 m wide
# (1.4x the robot's width) points straight at the goal and ends blind 1.3 m short of it; the
# way round goes back, down through a 0.8 m opening and along the bottom. This project's own scene.
name: dead_end_corridor
environment:
  min: [0, 0]
  max: [12, 6]
  obstacles:
    - {type: box, center: [5.5, 2.4], size: [7, 0.4]}      # corridor floor, y 2.2 .. 2.6
    - {type: box, center: [5.5, 3.15], size: [7, 0.4]}     # corridor roof, y 2.95 .. 3.35
    - {type: box, center: [9.2, 2.775], size: [0.4, 1.15]} # the dead end
    - {type: box, center: [2.2, 4.675], size: [0.4, 2.65]} # blocks the way over the roof
    - {type: box, center: [2.2, 1.5], size: [0.4, 1.4]}    # blocks the way under the floor but y 0 .. 0.8
    - {type: box, center: [9.2, 4.675], size: [0.4, 2.65]} # keeps the goal off the roof side
robots:
  - type: diff_drive
    start: [1.0, 2.775, 0]
    goal: [10.5, 2.775, 0]
goal_tolerance: {position: 0.5}
