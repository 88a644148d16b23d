# Unitree G1 changes speed and stride while walking, stops and stands, then walks on.
extends: g1_walk
description: Unitree G1 0.2 -> 0.5 m/s, a shorter period, a stop and a restart
duration_s: 18.0
gait:
  speed_mps: 0.2
  stop_s: null
  commands:
    - {t_s: 4.0, speed_mps: 0.5}
    - {t_s: 7.0, swing_period_s: 0.4}
    - {t_s: 10.0, stop: true}
    - {t_s: 12.0, stop: false, speed_mps: 0.3, swing_period_s: 0.45}
    - {t_s: 16.0, stop: true}
