# The adversarial "keyhole" unicycle world of the official BBoE benchmark (the RA-L rebuttal's
# failure case), transcribed from brsrikrishna/bidirectional_bundle_of_edges_BBoE
# trial_scripts/adversarial_unicycle_keyhole.py, module-level "geometry" block: rect() and the
# six-entry `obstacles` list, SquareEnvironment(ENV, ENV, obstacles, obs_buffers=False)
# (commit 9dfbbbccd7c9a635906b46b152cecffe6ea4635b, MIT licence). One fixed world: nothing in it
# is random, and the script builds no variants (it only runs BBoE at two budgets and a
# continuous-control RRT on this world).
#
# Its constants: ENV = 100, R_EFF = 0.2 (the agent's radius), BAND = 0.12, W = 2 R_EFF + BAND
# = 0.52 (slot width = chamber height), PLATE = 3.0, D = 4.0 (lateral jog), YC = 50 (chamber
# centre), X1 = 46 (left edge of slot 1; slot 2 is [X1 + D, X1 + D + W]). A full-width barrier:
# a top plate with slot 1 at x in [46, 46.52], a 0.52 m chamber at y in [49.74, 50.26] from
# x = 46 to 50.52, and a bottom plate with slot 2 at x in [50, 50.52]. The agent's centre has a
# 0.12 m band in each slot and in the chamber. The six rectangles, in the script's order, as
# centre and size (RectangleObstacle2D's own form; its min/max corners in each comment). The
# script's float arithmetic gives the chamber ends a height of 0.519999999999996; 0.52 is used
# here, a difference of 4e-15 m.
# Obstacles extend past the 0..100 walls (x from -5 to 105).
#
# obstacle_buffer 0: the script builds the world with obs_buffers=False, so the official
# 1.25 m buffer (0.0125 x (100 + 100) / 2) is off; the 1.25 m fixed-world buffer would close
# both slots. boundary_buffer 0.1: SquareEnvironment's own, unchanged. Start, goal and goal
# radius are the fixed unicycle world's (start (30, 90, 0), goal (79, 5, 0), radius 2.0; the
# goal test is on (x, y) only).
name: official_keyhole
environment:
  min: [0, 0]
  max: [100, 100]
  obstacle_buffer: 0
  boundary_buffer: 0.1
  obstacles:
    - {type: box, center: [20.5, 51.76], size: [51, 3]}      # top plate, left of slot 1:     x [-5, 46],      y [50.26, 53.26]
    - {type: box, center: [75.76, 51.76], size: [58.48, 3]}  # top plate, right of slot 1:    x [46.52, 105],  y [50.26, 53.26]
    - {type: box, center: [22.5, 48.24], size: [55, 3]}      # bottom plate, left of slot 2:  x [-5, 50],      y [46.74, 49.74]
    - {type: box, center: [77.76, 48.24], size: [54.48, 3]}  # bottom plate, right of slot 2: x [50.52, 105],  y [46.74, 49.74]
    - {type: box, center: [20.5, 50], size: [51, 0.52]}      # chamber end, left:             x [-5, 46],      y [49.74, 50.26]
    - {type: box, center: [77.76, 50], size: [54.48, 0.52]}  # chamber end, right:            x [50.52, 105],  y [49.74, 50.26]
robots:
  - type: official_unicycle
    start: [30, 90, 0]
    goal: [79, 5, 0]
goal_tolerance: {position: 2.0}
