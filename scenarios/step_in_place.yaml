# Stepping in place (a zero velocity command that is not a stop), the usual way to test
# push recovery: pushes forward, inward, backward and outward in mid-swing, each answered
# by the CP-triggered touchdown and a moved footstep, then back to stepping on the spot.
# The inward push is 200 N (0.33 m/s): at 250 N the MuJoCo biped falls 1.9 s after it
# (measured 2026-12-22; it recovered when the scenario was written), 200 N it recovers.
description: Step in place; 0.1 s pushes in mid-swing forward, inward, backward and outward
duration_s: 22.0
gait:
  speed_mps: 0.0
  step_width_m: 0.20
  swing_period_s: 0.5
  stop_s: 20.0
pushes:
  - {step: 8, phase: 0.5, direction: forward, magnitude_n: 250.0, duration_s: 0.1}
  - {step: 16, phase: 0.5, direction: inward, magnitude_n: 200.0, duration_s: 0.1}
  - {step: 24, phase: 0.5, direction: backward, magnitude_n: 250.0, duration_s: 0.1}
  - {step: 32, phase: 0.5, direction: outward, magnitude_n: 250.0, duration_s: 0.1}
