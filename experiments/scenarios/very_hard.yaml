# Benchmark world, very hard: four thick walls with 0.8-1.0 m gaps (two in some walls)
# and dense clutter between them; about 35 % coverage.
name: very_hard
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [4, 8], size: [1.5, 16]}
    - {type: box, center: [4, 18.45], size: [1.5, 3.1]}
    - {type: box, center: [8, 1.25], size: [1.5, 2.5]}
    - {type: box, center: [8, 7.2], size: [1.5, 7.6]}
    - {type: box, center: [8, 15.9], size: [1.5, 8.2]}
    - {type: box, center: [12, 8.5], size: [1.5, 17]}
    - {type: box, center: [12, 18.95], size: [1.5, 2.1]}
    - {type: box, center: [16, 2], size: [1.5, 4]}
    - {type: box, center: [16, 7.25], size: [1.5, 4.5]}
    - {type: box, center: [16, 15.2], size: [1.5, 9.6]}
    - {type: box, center: [1.4, 14.1], size: [1.3, 1.7]}
    - {type: polygon, vertices: [[17.7, 11.4], [18.7, 11.4], [18.2, 13.6]]}
    - {type: polygon, vertices: [[1.05, 9.45], [2.35, 9.45], [1.7, 10.55]]}
    - {type: polygon, vertices: [[17.35, 17.8], [17.88, 16.7], [18.92, 16.7], [19.45, 17.8], [18.92, 18.9], [17.88, 18.9]]}
    - {type: polygon, vertices: [[0.3, 4.6], [0.85, 3.75], [1.95, 3.75], [2.5, 4.6], [1.95, 5.45], [0.85, 5.45]]}
    - {type: polygon, vertices: [[0.3, 6.4], [1.9, 6.4], [1.1, 8.2]]}
    - {type: polygon, vertices: [[17.8, 15], [18.25, 14.25], [19.15, 14.25], [19.6, 15], [19.15, 15.75], [18.25, 15.75]]}
    - {type: box, center: [18.3, 7.7], size: [1.6, 1.2]}
    - {type: polygon, vertices: [[17.25, 2.2], [17.57, 1.55], [18.22, 1.55], [18.55, 2.2], [18.22, 2.85], [17.57, 2.85]]}
    - {type: polygon, vertices: [[13.6, 12.1], [14.6, 12.1], [14.1, 13.7]]}
    - {type: polygon, vertices: [[0.4, 18.6], [0.9, 18.05], [1.9, 18.05], [2.4, 18.6], [1.9, 19.15], [0.9, 19.15]]}
    - {type: polygon, vertices: [[9.7, 14.1], [9.95, 12.6], [10.45, 12.6], [10.7, 14.1], [10.45, 15.6], [9.95, 15.6]]}
    - {type: box, center: [1.6, 11.7], size: [1.6, 1.2]}
    - {type: polygon, vertices: [[9.25, 6.35], [10.35, 6.35], [9.8, 9.05]]}
    - {type: box, center: [6.1, 5.9], size: [1.1, 1.3]}
    - {type: polygon, vertices: [[13.3, 7], [13.6, 6.2], [14.2, 6.2], [14.5, 7], [14.2, 7.8], [13.6, 7.8]]}
robots:
  - type: diff_drive
    start: [1.8, 2, 0]
    goal: [18.2, 10, 0]
goal_tolerance: {position: 0.5}
