# Stepping stones on the LIPM simulator: 14 stones in two files (one per foot), lengths
# 0.25-0.35 m and gaps 0.10-0.20 m drawn with the seed, no ground between them. The
# pattern puts one footstep on each stone; the footstep MPC holds every footstep, sole and
# all, on its stone. A foot that lands off the stones is a fall.
description: LIPM biped over 14 stepping stones (no ground between), 0.3 m/s commanded, stop on the end pad
duration_s: 14.0
gait:
  speed_mps: 0.3
  swing_period_s: 0.7
  stop_s: 11.0
terrain:
  ground: false
  stepping_stones:
    count: 14
    length_m: [0.25, 0.35]
    gap_m: [0.10, 0.20]
    width_m: 0.16
    file_offset_m: 0.10
    seed: 3
simulator:
  backend: lipm
