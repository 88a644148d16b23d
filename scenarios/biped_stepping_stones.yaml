# The stepping_stones course in MuJoCo: 14 stones (0.25-0.35 m long, gaps 0.10-0.20 m,
# drawn with the seed) built into the scene as blocks over a pit. Each footstep must put
# the whole sole on its stone; a foot in the pit, or any other part of the robot touching
# a stone, is a fall.
extends: stepping_stones
description: MuJoCo biped over 14 stepping stones (no ground between), stop on the end pad
robot:
  min_swing_s: 0.25
  max_swing_s: 1.0
controller:
  rate_hz: 333.0
simulator:
  backend: mujoco
  model: biped
