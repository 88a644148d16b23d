# The default scenario (`mpc run`): Unitree G1 starts from standing, walks at 0.4 m/s,
# takes an inward and a forward push on its torso in mid-swing, moves the next footsteps
# inside their reach regions, walks on and stops.
extends: g1_walk
description: Unitree G1 at 0.4 m/s, an inward and a forward push in mid-swing
pushes:
  - {step: 10, phase: 0.5, direction: inward, magnitude_n: 80.0, duration_s: 0.1}
  - {step: 20, phase: 0.5, direction: forward, magnitude_n: 130.0, duration_s: 0.1}
