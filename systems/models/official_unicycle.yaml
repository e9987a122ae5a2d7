# official_unicycle: the unicycle of the official BBoE implementation
# (github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc:
# src/mapf_env_square_agent_unicycle.py and src/Agents/UniCycle.py, transcribed): first order,
# state (x, y, yaw), control (v, w), |v| <= 5 m/s, |w| <= pi/2 rad/s, a disc of radius 0.2 m.
dynamics: unicycle1
shape: circle
radius: 0.2
max_vel: 5.0
min_vel: -5.0
max_angular_vel: 1.5707963267948966
min_angular_vel: -1.5707963267948966
# The official model has no acceleration limits. These two bound only `bboe smooth` (BBoE's
# extension); the planners never read them.
max_acc_abs: 5.0
max_angular_acc: 1.5707963267948966
# The official distance is (x, y) only (GBRRT's Table I d_X for the unicycle): yaw weighs 0.
distance_weights: [1, 0]
# The official step is 0.1 s: its 1 s edges are checked at 10 states.
dt: 0.1
# The official Monte-Carlo planners propagate for a fixed 1 s (use_fixed_sampling_time).
edge_duration_steps: [10, 10]
