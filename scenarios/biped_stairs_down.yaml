# Down a flight of stairs in MuJoCo: the biped standing low (mpc/robots/biped_low.yaml, CoM
# 0.73 m) walks three steps on the approach, walks down 6 risers of 0.10 m with 0.30 m treads
# (one footstep per tread where the MPC keeps the pattern's), and stops on the landing.
# The flight is built into the scene as blocks with no floor beside them: a foot off the
# treads, or any other part of the robot touching a block, is a fall. The speed makes the
# stride the tread (0.43 m/s x 0.7 s = 0.30 m) and the first riser lies where the third
# approach footstep ends, so the stride runs on down the flight. The LIPM counterpart is
# stairs_down.
description: MuJoCo biped (low stance) down 6 steps (0.10 m rise, 0.30 m run), stop on the landing
duration_s: 12.0
robot:
  # biped_low's body as its model gives it (checked against the model on MuJoCo), so that
  # --sim lipm runs the same point mass
  com_height_m: 0.728
  leg_length_m: 0.888
  # forward_m 0.50: shortened by a 0.10 m drop to 0.32 m (docs/math.md), above the tread
  reach: {forward_m: 0.50, backward_m: 0.30, lateral_min_m: 0.10, lateral_max_m: 0.45}
  min_swing_s: 0.25
  max_swing_s: 1.0
gait:
  speed_mps: 0.43
  swing_period_s: 0.7
  # later than biped_stairs_up's 8 s: down the flight the biped puts both feet on some
  # treads (three of six, measured 2026-12-18) and needs the time to reach the landing
  stop_s: 9.0
terrain:
  ground: false
  stairs: {count: 6, rise_m: -0.10, run_m: 0.30, start_x_m: 1.05, approach_m: 1.6}
controller:
  rate_hz: 333.0
simulator:
  backend: mujoco
  model: biped_low
