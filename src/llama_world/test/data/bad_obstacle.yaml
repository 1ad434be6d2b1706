name: bad
bounds: {x_min: 0.0, x_max: 10.0, y_min: -5.0, y_max: 5.0}
resolution: 0.1
start: {x: 1.0, y: 0.0, yaw: 0.0}
goal: {x: 9.0, y: 0.0, tolerance: 0.5}
obstacles:
  - {type: box, x: 5.0, y: 0.0, size_x: 1.0, size_y: 1.0, height: 1.0}
  - {type: box, x: 5.0, y: 2.0, size_x: -1.0, size_y: 1.0, height: 1.0}
