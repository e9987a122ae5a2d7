# A car pulling one trailer (state x, y, car yaw, trailer yaw) among scattered blocks,
# about 10 % coverage; passages are wide enough for the trailer to follow.
name: car_with_trailer
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [5.4, 9], size: [1.1, 1.7]}
    - {type: box, center: [14.4, 17.7], size: [2.3, 1.8]}
    - {type: box, center: [15.1, 2.3], size: [1.7, 1.2]}
    - {type: box, center: [9.2, 10.1], size: [1.3, 2.1]}
    - {type: polygon, vertices: [[6.55, 15.55], [8.85, 15.55], [7.7, 18.05]]}
    - {type: box, center: [16.3, 8.7], size: [1.8, 1.1]}
    - {type: box, center: [1.6, 10.3], size: [1.9, 1.7]}
    - {type: polygon, vertices: [[3.4, 3], [4.6, 3], [4, 4.6]]}
    - {type: box, center: [2.1, 15], size: [1.1, 2.1]}
    - {type: polygon, vertices: [[13.55, 12.4], [14.12, 11.6], [15.27, 11.6], [15.85, 12.4], [15.27, 13.2], [14.12, 13.2]]}
    - {type: box, center: [7.9, 1.5], size: [1.2, 1.5]}
    - {type: box, center: [9.4, 5.1], size: [1.4, 1.2]}
    - {type: polygon, vertices: [[18.2, 3.7], [19.6, 3.7], [18.9, 5.1]]}
    - {type: polygon, vertices: [[18.25, 17.6], [19.35, 17.6], [18.8, 19.2]]}
    - {type: box, center: [18.7, 12.7], size: [1.3, 1.7]}
    - {type: box, center: [2.9, 19], size: [1.9, 1.2]}
    - {type: polygon, vertices: [[10.7, 0.85], [11.9, 0.85], [11.3, 1.95]]}
robots:
  - type: car_with_trailer
    start: [2, 3, 0, 0]
    goal: [17, 15, 0, 0]
goal_tolerance: {position: 0.5}
