# Boston Dynamics Spot takes a lateral and a forward push on its body in mid-swing.
extends: spot_trot
description: Spot trotting at 0.5 m/s, a lateral and a forward push in mid-swing
pushes:
  - {step: 10, phase: 0.5, direction_deg: 90.0, magnitude_n: 100.0, duration_s: 0.1}
  - {step: 20, phase: 0.5, direction: forward, magnitude_n: 150.0, duration_s: 0.1}
