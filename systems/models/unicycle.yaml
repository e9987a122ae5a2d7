# unicycle: dynobench's unicycle2_v0 (second-order unicycle), state (x, y, yaw, v, w), control (a, alpha).
dynamics: unicycle2
shape: box
size: [0.5, 0.25]           # box length along yaw and width, centred on (x, y)
max_vel: 0.5                # v and w are state components here, so these are state bounds
min_vel: -0.5
max_angular_vel: 0.5
min_angular_vel: -0.5
max_acc_abs: 0.25
max_angular_acc: 0.25
distance_weights: [1, 0.5, 0.25, 0.25]  # (x, y) share the first weight
dt: 0.1
integrator: rk4              # BBoE extension: rk4, or euler (dynobench's types always euler)
# BBoE extension: bundle edge durations in whole dt steps, [min, max].
edge_duration_steps: [5, 30]
# BBoE extension: a discrete action set (one list per control), or none: any control within bounds.
action_grid: ~
