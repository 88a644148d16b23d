description: Follow a path of waypoints and stop at the last one
duration_s: 25.0
gait:
  speed_mps: 0.4
  waypoints: [[2.0, 0.0], [3.5, 1.5], [3.5, 3.5], [1.5, 4.0]]
