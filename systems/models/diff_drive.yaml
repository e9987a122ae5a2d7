# diff_drive: dynobench's unicycle1_v0 (first-order unicycle), state (x, y, yaw), control (v, w).
dynamics: unicycle1
shape: box
size: [0.5, 0.25]           # box length along yaw and width, centred on (x, y)
max_vel: 0.5
min_vel: -0.5
max_angular_vel: 0.5
min_angular_vel: -0.5
max_acc_abs: 0.25           # BBoE extension (as dynobench's unicycle2_v0): limits the smoother honours
max_angular_acc: 0.25
distance_weights: [1, 0.5]  # (x, y) share the first weight
dt: 0.1
integrator: rk4              # BBoE extension: rk4, or euler (dynobench's types always euler)
# BBoE extension: bundle edge durations in whole dt steps, [min, max].
edge_duration_steps: [5, 20]
# BBoE extension: a discrete action set (one list per control), or none: any control within bounds.
action_grid: ~
