# The 25 m treaded-vehicle world of the official BBoE benchmark, transcribed from
# brsrikrishna/bidirectional_bundle_of_edges_BBoE trial_scripts/compare_treaded.py
# (commit 9dfbbbccd7c9a635906b46b152cecffe6ea4635b, MIT licence): 17 circles and 8 rectangles
# (centre and size), the start and the goal, a goal ball of radius 0.75 in the official
# distance sqrt(dx^2 + dy^2 + (0.25 dv_left)^2 + (0.25 dv_right)^2). Buffers as in its
# Environments.py: 0.0125 x (25 + 25) / 2 = 0.3125 around every obstacle, 0.1 inside the walls.
name: official_treaded_world
environment:
  min: [0, 0]
  max: [25, 25]
  obstacle_buffer: 0.3125
  boundary_buffer: 0.1
  obstacles:
    - {type: circle, center: [13.0791, 3.1891], radius: 1.2698}
    - {type: circle, center: [18.5953, 3.0493], radius: 2.1008}
    - {type: circle, center: [8.6808, 20.2341], radius: 1.9719}
    - {type: circle, center: [20.5508, 7.6111], radius: 1.2}
    - {type: circle, center: [22.2008, 2.1342], radius: 1.7089}
    - {type: circle, center: [3.5, 5.5], radius: 1.3}
    - {type: circle, center: [10.0, 7.5], radius: 1.4}
    - {type: circle, center: [15.0, 6.0], radius: 1.5}
    - {type: circle, center: [12.0, 13.5], radius: 1.6}
    - {type: circle, center: [19.0, 14.0], radius: 1.4}
    - {type: circle, center: [22.5, 11.0], radius: 1.3}
    - {type: circle, center: [5.5, 11.0], radius: 1.4}
    - {type: circle, center: [22.0, 19.5], radius: 1.3}
    - {type: circle, center: [16.5, 21.5], radius: 1.0}
    - {type: circle, center: [15.5, 16.5], radius: 1.1}
    - {type: circle, center: [10.5, 11.0], radius: 1.0}
    - {type: circle, center: [19.5, 22.0], radius: 0.8}
    - {type: box, center: [16.0563, 10.6531], size: [2.6279, 3.0003]}
    - {type: box, center: [4.22, 15.5657], size: [3.7204, 4.4958]}
    - {type: box, center: [1.3511, 19.6319], size: [2.1403, 2.0137]}
    - {type: box, center: [11.0985, 21.7218], size: [4.1401, 2.3027]}
    - {type: box, center: [8.0, 16.5], size: [2.5, 1.8]}
    - {type: box, center: [17.5, 19.5], size: [3.0, 2.2]}
    - {type: box, center: [3.5, 9.5], size: [2.0, 2.5]}
    - {type: box, center: [21.5, 17.0], size: [2.5, 1.8]}
robots:
  - type: treaded_vehicle
    start: [7.0, 2.0, 0, 0, 0]
    goal: [22.5, 23.5, 0, 0, 0]
goal_tolerance: {distance: 0.75}
