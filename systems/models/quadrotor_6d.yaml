# quadrotor_6d: the quadrotor of the official BBoE implementation
# (github.com/brsrikrishna/bidirectional_bundle_of_edges_BBoE, MIT, commit 9dfbbbc:
# src/Agents/QuadCopter6D.py, src/mapf_env_cuboid_agent_quadcopter6d.py and
# tools/generate_edge_bundles.py, transcribed). A translational double integrator without
# gravity or attitude: state (x, y, z, vx, vy, vz), control (ax, ay, az). Each velocity
# component saturates at +-max_vel, in every RK4 stage and after every step, as
# quad6D_move_vehicle_numba clamps it; each acceleration component lies in +-max_acc.
dynamics: double_integrator_3d
radius: 0.25                 # a sphere
max_vel: 0.5
max_acc: 2.0
# The official metric (nearest neighbours, d_X, r_k and the goal ball): unweighted 6-D
# Euclidean over (x, y, z, vx, vy, vz). (x, y) share the first weight, then z and the velocities.
distance_weights: [1, 1, 1, 1, 1]
dt: 0.1
integrator: rk4              # BBoE extension: rk4, or euler (dynobench's types always euler)
# Edges last 0.1-1.0 s (round(U(0.1, 1.0), 1)): 1-10 steps of 0.1 s.
edge_duration_steps: [1, 10]
# The official kd-tree over the edges' start velocities is unscaled (scales (1, 1, 1)).
near_scale: 1.0
# The official planners use 100 000 edges, drawn without replacement from a 200 000-edge
# bundle of i.i.d. edges: the same distribution as 100 000 edges sampled directly.
bundle_edges: 100000
# Its starts: 10 % of each velocity component exactly at a bound (either, at even odds).
bundle_extreme_fractions: [0.1, 0.1, 0.1]
action_grid: ~
