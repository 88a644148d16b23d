description: Walk, stop and stand, walk again, stop
duration_s: 16.0
gait:
  speed_mps: 0.5
  commands:
    - {t_s: 4.0, speed_mps: 0.0}
    - {t_s: 7.0, speed_mps: 0.5}
    - {t_s: 12.0, speed_mps: 0.0}
