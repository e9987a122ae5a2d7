# Benchmark world, easy: 20 m x 20 m, scattered blocks covering about 5 % of the area.
name: easy
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [17.6, 9.4], size: [2.1, 2.3]}
    - {type: polygon, vertices: [[9.05, 11.45], [11.35, 11.45], [10.2, 13.15]]}
    - {type: polygon, vertices: [[1.8, 14.65], [3.4, 14.65], [2.6, 16.55]]}
    - {type: box, center: [10.5, 2.1], size: [1.7, 1.4]}
    - {type: polygon, vertices: [[8.5, 8.9], [8.95, 8.2], [9.85, 8.2], [10.3, 8.9], [9.85, 9.6], [8.95, 9.6]]}
    - {type: polygon, vertices: [[5.25, 1.4], [7.15, 1.4], [6.2, 3.2]]}
    - {type: polygon, vertices: [[7, 18.2], [7.5, 16.8], [8.5, 16.8], [9, 18.2], [8.5, 19.6], [7.5, 19.6]]}
    - {type: polygon, vertices: [[10.75, 4.65], [12.25, 4.65], [11.5, 6.15]]}
robots:
  - type: diff_drive
    start: [2, 3, 0]
    goal: [17.5, 15, 0]
goal_tolerance: {position: 0.5}
