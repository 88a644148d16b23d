# Blocks standing on the floor, on the LIPM simulator: a low box (5 cm), a step (10 cm)
# and a block beside the path under the left foot (8 cm), with floor between them. Each
# footstep goes wholly on a block (at its top) or wholly on the floor; one over a block's
# edge is a fall. The pattern puts a footstep that would straddle an edge on the block or
# off it, whichever is nearer, and the step choosers keep it so. The CoM stays
# robot.com_height_m above the stance foot (docs/math.md, "Steps up and down").
description: LIPM biped over three blocks on the floor (5, 10 and 8 cm), 0.3 m/s, stop at 13 s
duration_s: 16.0
robot:
  com_height_m: 0.75
gait:
  speed_mps: 0.3
  swing_period_s: 0.7
  stop_s: 13.0
terrain:
  ground: true
  footholds:
    - {name: low box, height_m: 0.05, vertices: [[0.6, -0.4], [1.2, -0.4], [1.2, 0.4], [0.6, 0.4]]}
    - {name: step, height_m: 0.10, vertices: [[1.7, -0.4], [2.3, -0.4], [2.3, 0.4], [1.7, 0.4]]}
    - {name: left block, height_m: 0.08, vertices: [[2.8, 0.0], [3.2, 0.0], [3.2, 0.3], [2.8, 0.3]]}
simulator:
  backend: lipm
