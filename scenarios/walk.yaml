# Our own biped's walk: the MuJoCo biped starts from standing, walks at 0.5 m/s, takes an
# inward push in mid-swing and later a forward one, adjusts its steps, recovers, and stops.
# In MuJoCo the robot's body (mass, CoM height, leg length, soles) is read from
# models/biped.xml; with --sim lipm it is the default point-mass robot (60 kg, CoM 0.85 m).
description: MuJoCo biped at 0.5 m/s, an inward and a forward push in mid-swing, stop at 13 s
duration_s: 16.0
robot:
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
  - {step: 16, phase: 0.5, direction: forward, magnitude_n: 300.0, duration_s: 0.1}
controller:
  timing: mechanical
  rate_hz: 333.0
  # A push counts from 3 m/s^2 (F / m; the default 5 is a 300 N push on 60 kg): a push
  # toward the swing side late in the swing that stays below the threshold is met by the
  # crossing rule, which steps early where the CP was heading before the push (the
  # biped lost 45 and 90 deg at phase 0.75 to the clock with 5). Unpushed, the observer
  # reads at most 1.4 m/s^2 on the MuJoCo biped (p99 0.75).
  disturbance_threshold_mps2: 3.0
simulator:
  backend: mujoco
