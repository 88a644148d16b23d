description: Speed and stride changes during a run (0.3 -> 0.6 m/s, then a shorter period)
duration_s: 16.0
gait:
  speed_mps: 0.3
  swing_period_s: 0.5
  commands:
    - {t_s: 5.0, speed_mps: 0.6}
    - {t_s: 9.0, swing_period_s: 0.4}
    - {t_s: 12.0, speed_mps: 0.2, swing_period_s: 0.55}
