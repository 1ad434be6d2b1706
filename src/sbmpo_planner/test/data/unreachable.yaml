# The goal is walled in: no plan exists (sbmpo_plan exits 3).
name: unreachable
bounds: {x_min: 0.0, x_max: 10.0, y_min: 0.0, y_max: 6.0}
resolution: 0.05
start: {x: 2.0, y: 3.0, yaw: 0.0}
goal: {x: 8.0, y: 3.0, tolerance: 0.3}
obstacles:
  - {type: box, x: 6.9, y: 3.0, size_x: 0.2, size_y: 2.4}
  - {type: box, x: 9.1, y: 3.0, size_x: 0.2, size_y: 2.4}
  - {type: box, x: 8.0, y: 4.1, size_x: 2.4, size_y: 0.2}
  - {type: box, x: 8.0, y: 1.9, size_x: 2.4, size_y: 0.2}
