# The 20 m car-with-trailer world of the official BBoE benchmark, transcribed from
# brsrikrishna/bidirectional_bundle_of_edges_BBoE trial_scripts/compare_car_with_trailer.py
# (commit 9dfbbbccd7c9a635906b46b152cecffe6ea4635b, MIT licence): five rectangles given by centre
# and size, the start and the goal, a goal ball of radius 0.6 in the official distance
# sqrt(dx^2 + dy^2 + (0.25 dv)^2) (the model's distance_weights), so the car must arrive at
# |v| <= 2.4. Buffers as in its Environments.py: 0.0125 x (20 + 20) / 2 = 0.25 around every
# obstacle, 0.1 inside the walls. The plug closes the gap between the steps and the top block:
# the car leaves to the left, passes over the top block and comes down on the right.
name: official_car_with_trailer_world
environment:
  min: [0, 0]
  max: [20, 20]
  obstacle_buffer: 0.25
  boundary_buffer: 0.1
  obstacles:
    - {type: box, center: [10.0, 14.0], size: [10.0, 5.0]}
    - {type: box, center: [8.0, 2.5], size: [6.0, 5.0]}
    - {type: box, center: [13.0, 4.5], size: [4.0, 9.0]}
    - {type: box, center: [17.5, 4.0], size: [5.0, 8.0]}
    - {type: box, center: [12.5, 10.0], size: [5.0, 5.0]}
robots:
  - type: official_car_with_trailer
    start: [8.0, 6.5, 0, 0, 0, 0]
    goal: [18.0, 13.5, 0, 0, 0, 0]
goal_tolerance: {distance: 0.6}
