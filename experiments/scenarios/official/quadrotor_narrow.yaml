# The quadrotor world of the official BBoE benchmark, transcribed from
# brsrikrishna/bidirectional_bundle_of_edges_BBoE trial_scripts/compare_quadrotor_narrow.py
# (commit 9dfbbbccd7c9a635906b46b152cecffe6ea4635b, MIT licence): a 40 x 40 x 10 m box with two
# walls normal to x, each four cuboids around a 4 x 3 m hole (wall_with_hole(12, 4, 10, 14,
# 3.5, 6.5) and wall_with_hole(24, 4, 26, 30, 5.5, 8.5)). The start lines up with the first
# hole, the goal with the second. The script's docstring (holes in y, a diagonal path) is
# stale; this is what its code builds. Buffers as in its Environments.py: 0.0125 x (40 + 40 +
# 10) / 3 = 0.375 around every cuboid, 0.1 inside the walls. The goal: the unweighted 6-D ball
# of radius 2.0 around (36, 28, 7, 0, 0, 0) (agent_reached_goal, <=), so not at rest.
name: official_quadrotor_narrow
environment:
  min: [0, 0, 0]
  max: [40, 40, 10]
  obstacle_buffer: 0.375
  boundary_buffer: 0.1
  obstacles:
    - {type: cuboid, min: [12, 0, 0], max: [16, 10, 10]}
    - {type: cuboid, min: [12, 14, 0], max: [16, 40, 10]}
    - {type: cuboid, min: [12, 10, 0], max: [16, 14, 3.5]}
    - {type: cuboid, min: [12, 10, 6.5], max: [16, 14, 10]}
    - {type: cuboid, min: [24, 0, 0], max: [28, 26, 10]}
    - {type: cuboid, min: [24, 30, 0], max: [28, 40, 10]}
    - {type: cuboid, min: [24, 26, 0], max: [28, 30, 5.5]}
    - {type: cuboid, min: [24, 26, 8.5], max: [28, 30, 10]}
robots:
  - type: quadrotor_6d
    start: [4.0, 12.0, 5.0, 0.0, 0.0, 0.0]
    goal: [36.0, 28.0, 7.0, 0.0, 0.0, 0.0]
goal_tolerance:
  distance: 2.0
