# Down a flight of stairs on the LIPM simulator: 6 risers of 0.10 m down, treads 0.30 m deep,
# one footstep per tread, then the landing. No ground beside the flight: a foot that
# lands off the treads is a fall. The CoM stays robot.com_height_m above the stance foot
# (docs/math.md, "Steps up and down"); at 0.85 m the leg (1.0 m) could not reach a 0.30 m
# tread 0.10 m lower, at 0.75 m it reaches 0.36 m.
description: LIPM biped down 6 steps (0.10 m rise, 0.30 m run), 0.3 m/s commanded, stop on the landing
duration_s: 12.0
robot:
  com_height_m: 0.75
gait:
  speed_mps: 0.3
  swing_period_s: 0.7
  stop_s: 8.0
terrain:
  ground: false
  stairs: {count: 6, rise_m: -0.10, run_m: 0.30}
simulator:
  backend: lipm
