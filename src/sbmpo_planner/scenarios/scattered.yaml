# A field of small scattered obstacles (the paper's Fig. 9 problem): start and goal 22 m apart,
# cylinders of 0.3-0.45 m radius around and across the straight line.
name: scattered
frame_id: map
bounds: {x_min: -2.0, x_max: 24.0, y_min: -8.0, y_max: 8.0}
resolution: 0.05
start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 22.0, y: 0.0, tolerance: 0.5}
obstacles:
  - {type: cylinder, x: 2.0, y: -2.5, radius: 0.30, height: 1.0}
  - {type: cylinder, x: 3.0, y: 0.6, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 4.5, y: -1.5, radius: 0.35, height: 1.0}
  - {type: cylinder, x: 5.5, y: 1.8, radius: 0.45, height: 1.0}
  - {type: cylinder, x: 6.0, y: 3.8, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 6.5, y: -0.3, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 7.5, y: 2.6, radius: 0.30, height: 1.0}
  - {type: cylinder, x: 8.0, y: -2.2, radius: 0.45, height: 1.0}
  - {type: cylinder, x: 9.2, y: 0.9, radius: 0.35, height: 1.0}
  - {type: cylinder, x: 9.5, y: -3.5, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 10.0, y: -1.0, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 11.0, y: 2.0, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 11.8, y: 0.1, radius: 0.30, height: 1.0}
  - {type: cylinder, x: 12.5, y: -2.5, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 13.0, y: 3.6, radius: 0.35, height: 1.0}
  - {type: cylinder, x: 13.5, y: 1.2, radius: 0.45, height: 1.0}
  - {type: cylinder, x: 14.2, y: -0.8, radius: 0.35, height: 1.0}
  - {type: cylinder, x: 15.5, y: 2.4, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 16.0, y: 0.3, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 16.5, y: -3.2, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 17.0, y: -1.8, radius: 0.35, height: 1.0}
  - {type: cylinder, x: 18.0, y: 1.5, radius: 0.30, height: 1.0}
  - {type: cylinder, x: 18.8, y: -0.4, radius: 0.40, height: 1.0}
  - {type: cylinder, x: 20.0, y: 1.0, radius: 0.30, height: 1.0}
