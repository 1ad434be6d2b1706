# The goal lies inside a cylinder: sbmpo_plan must refuse it (exit 2).
name: goal_in_obstacle
bounds: {x_min: 0.0, x_max: 10.0, y_min: 0.0, y_max: 6.0}
resolution: 0.05
start: {x: 2.0, y: 3.0, yaw: 0.0}
goal: {x: 8.0, y: 3.0, tolerance: 0.3}
obstacles:
  - {type: cylinder, x: 8.0, y: 3.0, radius: 0.6}
