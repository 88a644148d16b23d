# Unitree G1 (MuJoCo Menagerie model from PyPI) starts from standing, walks at 0.4 m/s with
# mechanically timed footsteps and stops. On MuJoCo its body (33.3 kg, CoM height, leg
# length, soles) is read from the model, which the values below must match; with
# --sim lipm the point-mass robot has the same body.
description: Unitree G1 walks at 0.4 m/s from standing for 30+ steps, stops at 16 s
duration_s: 18.0
robot:
  mass_kg: 33.34
  com_height_m: 0.6552
  leg_length_m: 0.7032
  foot_length_m: 0.17
  foot_width_m: 0.05
  reach: {forward_m: 0.35, backward_m: 0.25, lateral_min_m: 0.14, lateral_max_m: 0.36}
  min_swing_s: 0.25
  max_swing_s: 0.7
  # The swing foot may be asked for 80 m/s^2, not the default 60 (its legs give 360 at
  # their torque limits; docs/math.md). Measured 2026-12-17 with the 8-direction sweep at
  # three phases (mpc sweep g1_walk --sim mujoco --set robot.swing_max_accel_mps2=...):
  # at 60 inward at 75% of the swing was lost to the clock (0.23 / 0.36 m/s), at 100
  # backward at 75% (0.59 / 0.86), at 80 none (README).
  swing_max_accel_mps2: 80.0
gait:
  speed_mps: 0.4
  step_width_m: 0.237
  swing_period_s: 0.45
  stop_s: 16.0
  # The target CoP 3.5 cm ahead of the sole centre: with the CoP centred the G1 (heavy
  # legs, CoM 2 cm behind its feet at the stance) lagged its pattern, 18 of 38 steps were
  # moved > 3.5 cm back and it walked at 0.36 m/s; at 0.035 1 of 38, at 0.405 m/s
  # (measured: mpc run g1_walk --set gait.cop_offset_forward_m=...).
  cop_offset_forward_m: 0.035
controller:
  timing: mechanical
  rate_hz: 333.0
  # Off for G1 (measured 2026-12-17): the guard keeps the CoM within the LIPM's leg reach,
  # the LIPM simulator's fall rule, not MuJoCo's; on G1 it lost the outward push at 25%
  # of the swing (0.31 -> 0.24 m/s, one failure at 0.25 while 0.30 survives) and moved six
  # other cells of the sweep by 0.03 m/s or less.
  stance_lean_guard: false
  # A push counts from 3 m/s^2, as on the biped (walk.yaml), not the default 5 (measured
  # 2026-12-17): a 0.28 m/s push at 45 deg late in the swing reads 2.8 m/s^2, went
  # unseen, and the foot came down early and short; the limits at 75% of the swing rose
  # 45 deg 0.25 -> 0.44 m/s, 90 deg 0.23 -> 0.39. Unpushed, g1_walk, g1_turn and
  # g1_speed_change step exactly as at 5; from 2 m/s^2 the observer's unpushed reading
  # starts to count (touchdowns move by up to 22 ms).
  # 2.4, not 3 (measured 2026-12-22): a 0.25 m/s inward push late in the swing (83.4 N,
  # 2.5 m/s^2) went unseen at 3, the foot came down early and G1 fell, while 0.30 and
  # 0.35 m/s were survived; at 2.4 the sweep's 75% inward limit rose 0.23 -> 0.41 m/s,
  # backward at 75% fell 1.07 -> 1.03, no other mechanical limit of the 8 cells moved by
  # more than 0.01 (mpc sweep g1_walk --sim mujoco --directions 4 --phases 0.5 0.75
  # --timing both --set controller.disturbance_threshold_mps2=...). Unpushed, g1_walk
  # steps at the same times; g1_turn and g1_speed_change move touchdowns by up to 9 ms.
  disturbance_threshold_mps2: 2.4
simulator:
  backend: mujoco
  model: g1
