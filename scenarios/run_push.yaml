# Running at 2 m/s (as run.yaml), pushed twice: sideways toward the stance foot's side
# early in a stance, then forward-left in mid-step. Mechanically-timed lift-off recovers
# from both; clock-timed lift-off (--timing clock) falls at the first.
extends: run
description: Run at 2 m/s; 0.1 s pushes of 1.5 m/s to the right and 2.3 m/s forward-left
pushes:
  - {step: 10, phase: 0.25, direction_deg: 270, magnitude_n: 900.0, duration_s: 0.1}
  - {step: 25, phase: 0.5, direction_deg: 45, magnitude_n: 1400.0, duration_s: 0.1}
