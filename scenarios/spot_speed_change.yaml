# Boston Dynamics Spot speeds up, shortens its period, and slows down again.
extends: spot_trot
description: Spot trot with speed and period changes (0.3 -> 0.6 m/s, 0.3 -> 0.25 s)
duration_s: 14.0
gait:
  speed_mps: 0.3
  stop_s: 12.0
  commands:
    - {t_s: 4.0, speed_mps: 0.6}
    - {t_s: 7.0, swing_period_s: 0.25}
    - {t_s: 10.0, speed_mps: 0.2, swing_period_s: 0.3}
