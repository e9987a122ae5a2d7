# The second-order unicycle (state x, y, yaw, v, w) among scattered blocks, about 12 % coverage;
# it starts and must stop at rest.
name: unicycle
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: polygon, vertices: [[3.1, 14.3], [3.4, 12.95], [4, 12.95], [4.3, 14.3], [4, 15.65], [3.4, 15.65]]}
    - {type: polygon, vertices: [[6.15, 14], [6.72, 13.25], [7.88, 13.25], [8.45, 14], [7.88, 14.75], [6.72, 14.75]]}
    - {type: polygon, vertices: [[6.9, 7.3], [9.1, 7.3], [8, 9.3]]}
    - {type: box, center: [12.4, 12.4], size: [1.8, 2]}
    - {type: polygon, vertices: [[13.7, 3.55], [15.1, 3.55], [14.4, 5.45]]}
    - {type: box, center: [2.5, 8.5], size: [1.5, 1.5]}
    - {type: box, center: [10.9, 3.2], size: [1.9, 1.9]}
    - {type: polygon, vertices: [[17.3, 7.3], [18.9, 7.3], [18.1, 9.3]]}
    - {type: polygon, vertices: [[7.3, 17], [9.5, 17], [8.4, 18]]}
    - {type: polygon, vertices: [[17.8, 13.7], [18.25, 12.95], [19.15, 12.95], [19.6, 13.7], [19.15, 14.45], [18.25, 14.45]]}
    - {type: box, center: [2.1, 4.7], size: [1.7, 2.3]}
    - {type: box, center: [6.7, 2.3], size: [2.5, 1.6]}
    - {type: polygon, vertices: [[11.4, 7.9], [11.85, 7.2], [12.75, 7.2], [13.2, 7.9], [12.75, 8.6], [11.85, 8.6]]}
    - {type: box, center: [3.4, 18.7], size: [2.1, 1.5]}
    - {type: polygon, vertices: [[12.65, 16.7], [15.15, 16.7], [13.9, 19.3]]}
    - {type: box, center: [18.2, 4.8], size: [1.2, 1.4]}
    - {type: box, center: [17.4, 1], size: [1.7, 1.3]}
    - {type: box, center: [18.5, 18.3], size: [1.2, 2.1]}
    - {type: box, center: [15.5, 13.3], size: [1, 1.1]}
robots:
  - type: unicycle
    start: [2, 2, 0, 0, 0]
    goal: [17, 16, 0, 0, 0]
goal_tolerance: {position: 0.5, state: {v: 0.05, w: 0.05}}  # at rest: |v| <= 0.05 m/s, |w| <= 0.05 rad/s
