# Narrow tier: one wall with a single gap 0.35 m wide, 1.4x the robot's 0.25 m width; the robot
# fits through only within about 0.2 rad of square to the wall. This project's own scene.
name: narrow_gap
environment:
  min: [0, 0]
  max: [10, 6]
  obstacles:
    - {type: box, center: [5, 1.4125], size: [0.4, 2.825]}   # y 0 .. 2.825
    - {type: box, center: [5, 4.5875], size: [0.4, 2.825]}   # y 3.175 .. 6: the gap is y 2.825 .. 3.175
robots:
  - type: diff_drive
    start: [1.5, 3, 0]
    goal: [8.5, 3, 0]
goal_tolerance: {position: 0.5}
