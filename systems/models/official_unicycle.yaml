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
integrator: rk4              # BBoE extension: rk4, or euler (dynobench's types always euler)
# The official Monte-Carlo planners propagate for a fixed 1 s (use_fixed_sampling_time).
edge_duration_steps: [10, 10]
# The official action set (GBRRT's maneuver library, trial_scripts/compare_*.py): v in
# {+-1, ..., +-5} m/s times w in {0, +-pi/18, ..., +-9 pi/18} rad/s, 190 actions. The default
# bundle is these 190 actions for 1 s each, and the Monte-Carlo planners draw from them.
# Unlike the official library (tools/generate_discrete_eb.py), whose stored end states come
# from trapezoidal speed profiles while planning replays the peak (v, w) as a constant, every
# edge here applies its constant (v, w) throughout, so stored and replayed motions agree.
action_grid:
  - [-5, -4, -3, -2, -1, 1, 2, 3, 4, 5]
  - [-1.5707963267948966, -1.3962634015954636, -1.2217304763960306, -1.0471975511965976, -0.8726646259971648, -0.6981317007977318, -0.5235987755982988, -0.3490658503988659, -0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988, 0.6981317007977318, 0.8726646259971648, 1.0471975511965976, 1.2217304763960306, 1.3962634015954636, 1.5707963267948966]
