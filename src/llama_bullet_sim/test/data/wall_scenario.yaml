# A 6 x 4 m field with a wall across it 2 m ahead of the start (node and CLI tests).
name: wall
frame_id: map
bounds: {x_min: -2.0, x_max: 4.0, y_min: -2.0, y_max: 2.0}
resolution: 0.05
start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 3.5, y: 1.5, tolerance: 0.3}
obstacles:
  - {type: box, x: 2.0, y: 0.0, yaw: 0.0, size_x: 0.2, size_y: 2.0, height: 0.6}
