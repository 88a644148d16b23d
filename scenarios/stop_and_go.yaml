description: Walk, stop and stand, walk again, stop
duration_s: 16.0
gait:
  speed_mps: 0.5
  commands:
    - {t_s: 4.0, stop: true}
    - {t_s: 7.0, stop: false}
    - {t_s: 12.0, stop: true}
