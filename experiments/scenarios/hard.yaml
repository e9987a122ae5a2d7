# Benchmark world, hard: three walls, each passable only through one 1.0-1.4 m gap,
# forcing a zigzag route, plus clutter; about 25 % coverage.
name: hard
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [5, 7.5], size: [0.8, 15]}
    - {type: box, center: [5, 18.1], size: [0.8, 3.8]}
    - {type: box, center: [10, 1.5], size: [0.8, 3]}
    - {type: box, center: [10, 12], size: [0.8, 16]}
    - {type: box, center: [15, 6], size: [0.8, 12]}
    - {type: box, center: [15, 16.7], size: [0.8, 6.6]}
    - {type: box, center: [2, 6], size: [1.5, 2.1]}
    - {type: box, center: [18.3, 9.7], size: [1.9, 3.7]}
    - {type: box, center: [7.1, 9.9], size: [1.6, 2.1]}
    - {type: box, center: [2.4, 12.2], size: [2.3, 3.7]}
    - {type: box, center: [17.5, 5.2], size: [2, 2.5]}
    - {type: box, center: [12.7, 6.6], size: [1.8, 1.7]}
    - {type: polygon, vertices: [[17.1, 16.5], [17.6, 15.4], [18.6, 15.4], [19.1, 16.5], [18.6, 17.6], [17.6, 17.6]]}
    - {type: polygon, vertices: [[11.55, 16.95], [13.05, 16.95], [12.3, 18.85]]}
    - {type: box, center: [18.2, 1.7], size: [2.3, 2.5]}
    - {type: polygon, vertices: [[11.85, 9.25], [13.75, 9.25], [12.8, 11.55]]}
    - {type: polygon, vertices: [[6.2, 1.15], [7.6, 1.15], [6.9, 4.85]]}
    - {type: box, center: [7.4, 18.4], size: [1.4, 2.3]}
    - {type: box, center: [7.6, 6.7], size: [1.7, 2]}
    - {type: box, center: [1.1, 16.8], size: [1.4, 3.1]}
robots:
  - type: diff_drive
    start: [2, 3, 0]
    goal: [18, 14, 0]
goal_tolerance: {position: 0.5}
