# Boston Dynamics Spot (MuJoCo Menagerie model from PyPI) trots at 0.5 m/s on diagonal
# pairs (front-left + hind-right, front-right + hind-left), each pair a virtual foot at its
# midpoint, touching down when the CP reaches its threshold. On MuJoCo the body (50.3 kg,
# CoM height, leg length, the pairs' feet) is read from the model, which the values below
# must match; with --sim lipm the point-mass robot has the same body.
description: Boston Dynamics Spot trots at 0.5 m/s for 30+ steps, stops at 12 s
duration_s: 14.0
robot:
  mass_kg: 50.34
  com_height_m: 0.4431
  leg_length_m: 0.6567
  contact_points_m: [[0.29785, 0.1658], [-0.29785, -0.1658]]
  foot_length_m: 0.02
  foot_width_m: 0.02
  reach: {forward_m: 0.30, backward_m: 0.20, lateral_min_m: -0.12, lateral_max_m: 0.12}
  min_swing_s: 0.15
  max_swing_s: 0.5
  # Spot's light legs can move a foot far faster than the default 60 m/s^2 (at their
  # torque limits, the base held, 798 m/s^2; docs/math.md). At 60 the swing-reach box and
  # the descent time held back where and when a pushed foot could land: the 8-direction
  # sweep's mechanical limits summed 18.4 m/s and backward at 25% of the swing was lost to
  # the clock (0.93 / 0.96); at 200, 26.7 m/s and every cell won (measured 2026-12-17,
  # mpc sweep spot_trot --sim mujoco --set robot.swing_max_accel_mps2=200).
  swing_max_accel_mps2: 200.0
gait:
  speed_mps: 0.5
  step_width_m: 0.0
  swing_period_s: 0.3
  stop_s: 12.0
controller:
  timing: mechanical
  rate_hz: 333.0
  disturbance_threshold_mps2: 2.5
simulator:
  backend: mujoco
  model: spot
