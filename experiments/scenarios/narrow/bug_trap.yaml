# Narrow tier: a bug trap. The robot starts in a 2 m room facing the goal; the room's only mouth,
# 0.35 m wide (1.4x the robot's width), faces away from the goal. This project's own scene.
name: bug_trap
environment:
  min: [0, 0]
  max: [12, 8]
  obstacles:
    - {type: box, center: [4, 5.2], size: [3.2, 0.4]}       # top wall, x 2.4 .. 5.6
    - {type: box, center: [4, 2.8], size: [3.2, 0.4]}       # bottom wall
    - {type: box, center: [5.4, 4], size: [0.4, 2]}         # back wall, toward the goal
    - {type: box, center: [2.6, 4.6], size: [0.4, 0.825]}   # front wall above the mouth: y 4.1875 .. 5.0125
    - {type: box, center: [2.6, 3.4], size: [0.4, 0.825]}   # below it: the mouth is y 3.8125 .. 4.1875
robots:
  - type: diff_drive
    start: [4.2, 4, 0]
    goal: [10, 4, 0]
goal_tolerance: {position: 0.5}
