# official_car_with_trailer: the car with trailer of the official BBoE implementation
# (github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc:
# src/Agents/CarWithTrailer.py, get_car_with_trailer_agent(1) in
# src/mapf_env_square_agent_car_with_trailer.py, transcribed). State (x, y, yaw, v, steer, yaw1),
# control (a, steer_rate); speed and steering saturate at their limits, as the official
# equations clamp them; wheelbase and hitch length are 1.
dynamics: official_car_with_trailer
shape: circle
radius: 0.4                 # the only collision body; the trailer is not checked
max_vel: 4.0                # |v|
max_steering_abs: 1.0471975511965976  # |steer| <= pi/3
max_acc_abs: 4.0            # |a|, the sampling bound of the official controls
max_steering_rate_abs: 2.0  # |steer_rate|
# The official d_X: sqrt(dx^2 + dy^2 + (0.25 dv)^2); yaw, steer and yaw1 weigh 0.
distance_weights: [1, 0, 0.25, 0, 0]
dt: 0.1
integrator: rk4              # BBoE extension: rk4, or euler (dynobench's types always euler)
# Official durations are round(U(0.1, 1.0), 1) s: 1 to 10 steps (ours uniform over the steps).
edge_duration_steps: [1, 10]
# The official kd-tree ball of radius 0.1 over (v / 4, steer / (pi/3), yaw1 / pi). Here the
# third coordinate is the hitch angle yaw - yaw1, which is what a pose transform leaves
# unchanged (the official code keys the absolute yaw1, see paper/official_benchmark/).
near_scales: [4.0, 1.0471975511965976, 3.141592653589793]
# The official planners use a fixed random half of a 100 000-edge bundle: 50 000 edges.
bundle_edges: 50000
# The official bundle's starts: 10 % of speeds and of steering angles exactly at a bound (either,
# at even odds), 5 % of trailer angles, the rest uniform (tools/generate_edge_bundles.py,
# _sample_with_extremes).
bundle_extreme_fractions: [0.1, 0.1, 0.05]
action_grid: ~
