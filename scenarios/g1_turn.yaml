# Unitree G1 walks at 0.4 m/s, turns 90 degrees left on an arc, then walks straight on.
extends: g1_walk
description: Unitree G1 at 0.4 m/s, a 90 deg left turn on an arc, stop at 14 s
duration_s: 16.0
gait:
  stop_s: 14.0
  commands:
    - {t_s: 3.0, yaw_rate_radps: 0.3927}  # pi/2 over 4 s
    - {t_s: 7.0, yaw_rate_radps: 0.0}
