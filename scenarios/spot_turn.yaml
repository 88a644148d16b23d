# Boston Dynamics Spot trots at 0.4 m/s, turns 90 degrees left on an arc, trots on.
extends: spot_trot
description: Spot trotting at 0.4 m/s, a 90 deg left turn on an arc
duration_s: 14.0
gait:
  speed_mps: 0.4
  stop_s: 12.0
  commands:
    - {t_s: 3.0, yaw_rate_radps: 0.3927}  # pi/2 over 4 s
    - {t_s: 7.0, yaw_rate_radps: 0.0}
