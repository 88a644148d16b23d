description: A keep-out strip across the path at x = 2.0-2.1 m; the footsteps move around it
duration_s: 10.0
gait:
  speed_mps: 0.5
obstacles:
  - name: strip
    vertices: [[2.0, -0.6], [2.1, -0.6], [2.1, 0.6], [2.0, 0.6]]
