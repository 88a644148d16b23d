# Unitree Go1 trots at 0.4 m/s from a robot description file of one's own (go1.yaml beside
# this file): mpc run docs/robots/go1_trot.yaml. The body values repeat the model's (on
# MuJoCo they are read from it and must agree), so --sim lipm runs the same robot.
description: Unitree Go1 (a description file, not a built-in) trots at 0.4 m/s, stops at 10 s
duration_s: 12.0
robot:
  mass_kg: 12.743
  com_height_m: 0.2688
  leg_length_m: 0.417
  foot_length_m: 0.02
  foot_width_m: 0.02
  contact_points_m: [[0.1881, 0.12675], [-0.1881, -0.12675]]
  reach: {forward_m: 0.20, backward_m: 0.14, lateral_min_m: -0.10, lateral_max_m: 0.10}
  min_swing_s: 0.15
  max_swing_s: 0.45
gait:
  speed_mps: 0.4
  step_width_m: 0.0
  swing_period_s: 0.25
  stop_s: 10.0
controller:
  timing: mechanical
  rate_hz: 333.0
  disturbance_threshold_mps2: 2.5
simulator:
  backend: mujoco
  model: go1.yaml
