# car_with_trailer: dynobench's car1_v0 (car_with_trailers, one trailer),
# state (x, y, yaw0, yaw1), control (v, phi).
dynamics: car_with_trailers
num_trailers: 1
shape: box
shape_trailer: box
size: [0.5, 0.25]           # car box, centred on (x, y) along yaw0
size_trailer: [0.3, 0.25]   # trailer box, centred hitch_lengths[0] behind (x, y) along yaw1
l: 0.25                     # car wheelbase
hitch_lengths: [0.5]
max_vel: 0.5
min_vel: -0.1
max_steering_abs: 1.047198  # pi / 3
max_acc_abs: 0.25           # BBoE extension (as dynobench's unicycle2_v0): |dv/dt| the smoother honours
max_angular_vel: 10         # dynobench's time lower bound only; unused by BBoE
diff_max_abs: 0.785398      # jackknife limit on |yaw0 - yaw1|: dynobench's default pi / 4
distance_weights: [1, 0.5, 0.5]  # (x, y) share the first weight
dt: 0.1
integrator: rk4              # BBoE extension: rk4, or euler (dynobench's types always euler)
# BBoE extension: bundle edge durations in whole dt steps, [min, max].
edge_duration_steps: [5, 30]
# BBoE extension: a discrete action set (one list per control), or none: any control within bounds.
action_grid: ~
