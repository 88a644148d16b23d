# A push on the stepping stones: the stepping_stones course with a backward push in the
# middle of step 6's swing. The stone the pattern planned cannot absorb it (the CP would
# need a step beyond its far edge), so the footstep MPC puts the foot on the next stone of
# its file instead, the touchdown still CP-triggered, and the robot walks on.
extends: stepping_stones
description: LIPM biped on 14 stepping stones, a backward push mid-swing answered by stepping to another stone
pushes:
  - {step: 6, phase: 0.5, direction: backward, magnitude_n: 250.0, duration_s: 0.1}
# The step back costs a step: stop later, so the robot still stops on the end pad.
duration_s: 16.0
gait:
  stop_s: 12.5
