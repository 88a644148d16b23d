description: Walk at 0.4 m/s and turn 90 degrees left on an arc, then walk straight on
duration_s: 14.0
gait:
  speed_mps: 0.4
  commands:
    - {t_s: 3.0, yaw_rate_radps: 0.3927}  # pi/2 over 4 s
    - {t_s: 7.0, yaw_rate_radps: 0.0}
