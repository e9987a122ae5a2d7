# treaded_vehicle: the treaded vehicle of the official BBoE implementation
# (github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc:
# src/Agents/TreadedVehicle.py and src/mapf_env_square_agent_treaded.py, transcribed).
# State (x, y, yaw, v_left, v_right), control (a_left, a_right); the tread speeds saturate.
dynamics: treaded
shape: circle
radius: 0.4
max_tread_vel: 5.0
max_tread_acc: 10.0
track_width: 1.0
# The official d_X: sqrt(dx^2 + dy^2 + (0.25 dv_left)^2 + (0.25 dv_right)^2); yaw weighs 0.
distance_weights: [1, 0, 0.25, 0.25]
dt: 0.1
integrator: rk4              # BBoE extension: rk4, or euler (dynobench's types always euler)
edge_duration_steps: [1, 10]
# The official kd-tree ball of radius 0.1 over (v_left / 5, v_right / 5).
near_scales: [5.0, 5.0]
bundle_edges: 50000
# The official bundle's starts: 10 % of each tread speed exactly at a bound (either, at even
# odds), the rest uniform (tools/generate_edge_bundles.py, _sample_with_extremes).
bundle_extreme_fractions: [0.1, 0.1]
action_grid: ~
