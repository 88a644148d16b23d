description: Walk at 0.5 m/s; a 0.1 s forward push at mid-swing of step 8 (clock timing falls; try --timing clock)
duration_s: 10.0
gait:
  speed_mps: 0.5
pushes:
  - {step: 8, phase: 0.5, direction: forward, magnitude_n: 600.0, duration_s: 0.1}
