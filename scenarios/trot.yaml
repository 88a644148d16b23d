# The quadruped trots at 0.5 m/s in MuJoCo: diagonal leg pairs are the planner's two feet
# (front-left + rear-right, front-right + rear-left), each a virtual foot at the pair's
# midpoint; a pair touches down when the CP reaches its threshold.
# The robot's body (mass, CoM height, leg length, the pairs' feet) is that of
# models/quadruped.xml (on MuJoCo it is read from the model, which these values must match);
# with --sim lipm the point-mass robot has the same body.
description: MuJoCo quadruped trotting at 0.5 m/s for 30+ steps, stop at 12 s
duration_s: 14.0
robot:
  mass_kg: 16.0
  com_height_m: 0.2787
  leg_length_m: 0.3913
  foot_length_m: 0.02
  foot_width_m: 0.02
  contact_points_m: [[0.19, 0.11], [-0.19, -0.11]]
  # Pair reach: the virtual feet of a trot sit under the body, so the next pair may land
  # either side of the last one (lateral_min_m < 0).
  reach: {forward_m: 0.22, backward_m: 0.15, lateral_min_m: -0.10, lateral_max_m: 0.10}
  min_swing_s: 0.15
  max_swing_s: 0.5
gait:
  speed_mps: 0.5
  step_width_m: 0.0
  swing_period_s: 0.3
  stop_s: 12.0
controller:
  timing: mechanical
  rate_hz: 333.0
  # A 16 kg robot: a 0.1 s push of 0.25 m/s is 2.5 m/s^2, half the biped's threshold
  # (measured: at 5.0 pushes of 0.4 m/s went undetected and fell the trot).
  disturbance_threshold_mps2: 2.5
simulator:
  backend: mujoco
  model: quadruped
