# Open field for the tracker node test: goals straight ahead, and a cylinder to aim into.
name: tracker_field
bounds: {x_min: -2.0, x_max: 14.0, y_min: -4.0, y_max: 4.0}
resolution: 0.05
start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 3.0, y: 0.0, tolerance: 0.4}
obstacles:
  - {type: cylinder, x: 12.0, y: 2.5, radius: 0.6}
