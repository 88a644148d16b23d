# Blocks standing on the floor, in MuJoCo: the biped standing low (biped_low, CoM 0.73 m)
# walks over a low box (5 cm), a step (10 cm) and a box of 8 cm, with floor between them.
# Each footstep goes wholly on a block or wholly on the floor; any part of the robot but a
# foot touching a block or the floor is a fall. The LIPM counterpart is blocks, whose
# third block lies beside the path under the left foot only: here it spans the path, as
# the biped drifts up to 15 cm sideways over the course and missed a block that narrow.
description: MuJoCo biped (low stance) over three blocks on the floor (5, 10 and 8 cm), stop at 13 s
duration_s: 16.0
robot:
  com_height_m: 0.728
  leg_length_m: 0.888
gait:
  speed_mps: 0.3
  swing_period_s: 0.7
  stop_s: 13.0
terrain:
  ground: true
  footholds:
    - {name: low box, height_m: 0.05, vertices: [[0.6, -0.4], [1.2, -0.4], [1.2, 0.4], [0.6, 0.4]]}
    - {name: step, height_m: 0.10, vertices: [[1.7, -0.4], [2.3, -0.4], [2.3, 0.4], [1.7, 0.4]]}
    - {name: box, height_m: 0.08, vertices: [[2.8, -0.4], [3.4, -0.4], [3.4, 0.4], [2.8, 0.4]]}
controller:
  rate_hz: 333.0
simulator:
  backend: mujoco
  model: biped_low
