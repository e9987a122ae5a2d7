# Narrow tier: two walls, each with one gap 0.33 m wide (1.32x the robot's width), the gaps at
# opposite ends, so the robot must line up twice with a turn between. This project's own scene.
name: narrow_zigzag
environment:
  min: [0, 0]
  max: [10, 6]
  obstacles:
    - {type: box, center: [3.5, 0.6675], size: [0.4, 1.335]}  # gap y 1.335 .. 1.665
    - {type: box, center: [3.5, 3.8325], size: [0.4, 4.335]}
    - {type: box, center: [6.5, 2.1675], size: [0.4, 4.335]}  # gap y 4.335 .. 4.665
    - {type: box, center: [6.5, 5.3325], size: [0.4, 1.335]}
robots:
  - type: diff_drive
    start: [1, 4.5, 0]
    goal: [9, 1.5, 0]
goal_tolerance: {position: 0.5}
