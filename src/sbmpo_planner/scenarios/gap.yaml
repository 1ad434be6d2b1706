# A wall across the field with one narrow gap off the straight line (the paper's Fig. 8 problem):
# start and goal are 16 m apart, the gap (1.2 m wide, centred at y = 3 m) forces a detour.
name: gap
frame_id: map
bounds: {x_min: -2.0, x_max: 20.0, y_min: -8.0, y_max: 8.0}
resolution: 0.05
start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 16.0, y: 0.0, tolerance: 0.5}
obstacles:
  - {type: box, x: 8.0, y: -2.8, yaw: 0.0, size_x: 0.4, size_y: 10.4, height: 1.0}
  - {type: box, x: 8.0, y: 5.8, yaw: 0.0, size_x: 0.4, size_y: 4.4, height: 1.0}
