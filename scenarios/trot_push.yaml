# The trotting quadruped takes a lateral and a forward push on the trunk in mid-swing.
extends: trot
description: MuJoCo quadruped trotting at 0.5 m/s, a lateral and a forward push in mid-swing
pushes:
  - {step: 10, phase: 0.5, direction_deg: 90.0, magnitude_n: 40.0, duration_s: 0.1}
  - {step: 20, phase: 0.5, direction: forward, magnitude_n: 60.0, duration_s: 0.1}
