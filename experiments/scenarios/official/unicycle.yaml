# The fixed 100 m unicycle world of the official BBoE benchmark, transcribed from
# brsrikrishna/bidirectional_bundle_of_edges_BBoE trial_scripts/compare_unicycle.py
# (commit 9dfbbbccd7c9a635906b46b152cecffe6ea4635b, MIT licence): its 33 circles and
# 25 rectangles, start, goal and goal radius. The source gives every number to 4 decimals,
# so these are the rounded values, not the full-precision draws. Its comment says the world
# is the Hard tier at curated env seed 46131 of compare_difficulty_curated.py; it agrees with
# tiers/hard_46131.yaml to those 4 decimals (experiments/official/generate_tiers_test.py).
# Start, goal and goal radius are the tiers' own. Obstacles may extend past the 0..100 walls.
name: official_unicycle_world
environment:
  min: [0, 0]
  max: [100, 100]
  obstacle_buffer: 1.25
  boundary_buffer: 0.1
  obstacles:
    - {type: circle, center: [4.728, 71.1084], radius: 4.8503}
    - {type: circle, center: [95.1437, 44.7364], radius: 5.3812}
    - {type: circle, center: [26.2557, 72.9904], radius: 4.4192}
    - {type: circle, center: [64.0323, 94.2136], radius: 4.9226}
    - {type: circle, center: [46.618, 31.3614], radius: 4.0535}
    - {type: circle, center: [84.7776, 40.3829], radius: 5.7209}
    - {type: circle, center: [46.8831, 50.4821], radius: 5.3116}
    - {type: circle, center: [38.5017, 25.2092], radius: 5.7481}
    - {type: circle, center: [12.2435, 32.3249], radius: 5.0544}
    - {type: circle, center: [57.3401, 25.7696], radius: 4.3951}
    - {type: circle, center: [95.1684, 40.6942], radius: 5.5478}
    - {type: circle, center: [48.1801, 79.6717], radius: 4.5356}
    - {type: circle, center: [72.8617, 48.0098], radius: 4.9581}
    - {type: circle, center: [9.2336, 85.289], radius: 5.8196}
    - {type: circle, center: [44.5743, 37.487], radius: 4.15}
    - {type: circle, center: [97.2016, 37.0088], radius: 5.1752}
    - {type: circle, center: [24.965, 38.3652], radius: 5.3928}
    - {type: circle, center: [4.4601, 12.1331], radius: 4.8014}
    - {type: circle, center: [83.1934, 31.0452], radius: 5.5106}
    - {type: circle, center: [71.1277, 34.4686], radius: 5.5136}
    - {type: circle, center: [88.1508, 67.0991], radius: 4.0413}
    - {type: circle, center: [10.0939, 48.5954], radius: 4.3324}
    - {type: circle, center: [90.9893, 30.2436], radius: 5.3024}
    - {type: circle, center: [7.8265, 94.8158], radius: 4.1126}
    - {type: circle, center: [69.3942, 57.1883], radius: 4.9337}
    - {type: circle, center: [96.2347, 48.3807], radius: 5.7634}
    - {type: circle, center: [43.3506, 28.1864], radius: 4.5507}
    - {type: circle, center: [57.9631, 84.123], radius: 5.1935}
    - {type: circle, center: [89.1343, 74.6027], radius: 4.1076}
    - {type: circle, center: [37.1139, 8.7152], radius: 4.4701}
    - {type: circle, center: [13.1943, 3.6775], radius: 5.9519}
    - {type: circle, center: [17.3332, 73.608], radius: 4.5046}
    - {type: circle, center: [90.3713, 31.588], radius: 5.0149}
    - {type: box, center: [16.7098, 16.9611], size: [10.8686, 8.5024]}
    - {type: box, center: [21.0424, 51.6855], size: [10.5168, 9.3864]}
    - {type: box, center: [87.5924, 97.359], size: [8.8218, 9.4436]}
    - {type: box, center: [69.2475, 20.9249], size: [10.7889, 8.6901]}
    - {type: box, center: [6.7638, 47.5327], size: [8.5484, 7.7492]}
    - {type: box, center: [88.0585, 8.4206], size: [9.8547, 10.5486]}
    - {type: box, center: [2.5603, 76.4629], size: [9.7399, 7.4066]}
    - {type: box, center: [17.5367, 6.1873], size: [9.7904, 8.909]}
    - {type: box, center: [52.2582, 89.0204], size: [8.1154, 7.9922]}
    - {type: box, center: [54.886, 52.4636], size: [10.1351, 7.7044]}
    - {type: box, center: [74.8421, 11.7063], size: [10.2229, 7.1359]}
    - {type: box, center: [41.6773, 18.5897], size: [8.851, 8.9693]}
    - {type: box, center: [40.2649, 96.7344], size: [8.0322, 7.8306]}
    - {type: box, center: [44.0761, 41.8925], size: [9.0145, 10.7516]}
    - {type: box, center: [96.9435, 86.3312], size: [9.5088, 10.4911]}
    - {type: box, center: [20.7034, 45.4841], size: [7.3415, 10.868]}
    - {type: box, center: [94.2697, 65.9418], size: [8.1842, 7.6518]}
    - {type: box, center: [94.8467, 36.5604], size: [10.8719, 8.0919]}
    - {type: box, center: [50.79, 24.2166], size: [9.2079, 8.3341]}
    - {type: box, center: [66.2407, 59.1539], size: [10.258, 10.648]}
    - {type: box, center: [22.6719, 3.4642], size: [7.4709, 8.0117]}
    - {type: box, center: [43.9868, 70.0384], size: [9.022, 8.6638]}
    - {type: box, center: [9.3382, 75.392], size: [7.3146, 9.2339]}
    - {type: box, center: [12.785, 87.0119], size: [7.6349, 9.7555]}
    - {type: box, center: [86.7186, 22.1514], size: [10.3965, 10.6846]}
robots:
  - type: official_unicycle
    start: [30, 90, 0]
    goal: [79, 5, 0]
goal_tolerance: {position: 2.0}
