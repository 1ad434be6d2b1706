# The start pose lies inside a box: sbmpo_plan must refuse it (exit 2).
name: start_in_obstacle
bounds: {x_min: 0.0, x_max: 10.0, y_min: 0.0, y_max: 6.0}
resolution: 0.05
start: {x: 2.0, y: 3.0, yaw: 0.0}
goal: {x: 8.0, y: 3.0, tolerance: 0.5}
obstacles:
  - {type: box, x: 2.0, y: 3.0, size_x: 1.0, size_y: 1.0}
