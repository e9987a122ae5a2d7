# Benchmark world, medium: two walls with 3 m doorways plus clutter, about 15 % coverage.
name: medium
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [7, 4.25], size: [0.5, 8.5]}
    - {type: box, center: [7, 15.75], size: [0.5, 8.5]}
    - {type: box, center: [13.5, 1.75], size: [0.5, 3.5]}
    - {type: box, center: [13.5, 10.75], size: [0.5, 8.5]}
    - {type: box, center: [13.5, 19], size: [0.5, 2]}
    - {type: box, center: [1.9, 16.9], size: [2.5, 2.1]}
    - {type: polygon, vertices: [[9.65, 2.6], [10.07, 1.55], [10.93, 1.55], [11.35, 2.6], [10.93, 3.65], [10.07, 3.65]]}
    - {type: box, center: [2.8, 9.5], size: [1.3, 1.4]}
    - {type: box, center: [17.7, 16], size: [1.6, 2.2]}
    - {type: box, center: [1.6, 4.7], size: [1.6, 2.4]}
    - {type: box, center: [2.2, 13], size: [1.4, 1.4]}
    - {type: polygon, vertices: [[15.4, 9.55], [16.8, 9.55], [16.1, 10.85]]}
    - {type: polygon, vertices: [[16.4, 6.1], [16.8, 5.55], [17.6, 5.55], [18, 6.1], [17.6, 6.65], [16.8, 6.65]]}
    - {type: polygon, vertices: [[9, 7.5], [10.4, 7.5], [9.7, 9.9]]}
    - {type: box, center: [16, 2.8], size: [1.2, 1.7]}
    - {type: box, center: [10.4, 11.7], size: [2.2, 1.2]}
    - {type: polygon, vertices: [[9.35, 16.6], [9.72, 15.75], [10.47, 15.75], [10.85, 16.6], [10.47, 17.45], [9.72, 17.45]]}
    - {type: box, center: [4.5, 1.8], size: [1.6, 2.5]}
    - {type: box, center: [18.8, 9.3], size: [1.6, 2.1]}
    - {type: box, center: [18.7, 1.8], size: [1.1, 2.3]}
    - {type: polygon, vertices: [[4.45, 12.8], [5.55, 12.8], [5, 15.2]]}
    - {type: polygon, vertices: [[3.75, 5.7], [4.02, 5.05], [4.58, 5.05], [4.85, 5.7], [4.58, 6.35], [4.02, 6.35]]}
    - {type: box, center: [5, 17.2], size: [1.1, 1]}
    - {type: polygon, vertices: [[9.05, 5.6], [9.47, 4.95], [10.33, 4.95], [10.75, 5.6], [10.33, 6.25], [9.47, 6.25]]}
robots:
  - type: diff_drive
    start: [1.5, 2, 0]
    goal: [17, 12, 0]
goal_tolerance: {position: 0.5}
