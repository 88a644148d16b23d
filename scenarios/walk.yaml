# The default scenario: start from standing, walk at 0.5 m/s, take a sideways push in
# mid-swing, adjust the next step, recover, and stop.
description: Walk at 0.5 m/s, an inward push at mid-swing of step 8, stop at 13 s
duration_s: 16.0
robot:
  mass_kg: 60.0
  com_height_m: 0.85
  leg_length_m: 1.0
  foot_length_m: 0.22
  foot_width_m: 0.10
  reach: {forward_m: 0.45, backward_m: 0.30, lateral_min_m: 0.10, lateral_max_m: 0.45}
  min_swing_s: 0.25
  max_swing_s: 0.8
gait:
  speed_mps: 0.5
  step_width_m: 0.20
  swing_period_s: 0.5
  stop_s: 13.0
pushes:
  - {step: 8, phase: 0.5, direction: inward, magnitude_n: 150.0, duration_s: 0.1}
controller:
  timing: mechanical
  rate_hz: 333.0
simulator:
  backend: lipm
