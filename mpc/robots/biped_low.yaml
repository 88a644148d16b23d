# mpc's own biped (models/biped.xml) standing lower, for terrain: knees bent to 1.4 rad,
# the CoM at about 0.71 m instead of 0.80 m. A lower CoM leaves the leg room to step onto
# a block 0.10 m higher than the stance foot: the horizontal reach of such a step is
# sqrt(l^2 - (z0 + dh)^2) (docs/math.md, "Steps up and down"), 0.375 m here against
# none at the standing height of `biped`.
name: biped_low
summary: mpc's own biped standing lower (CoM about 0.71 m) for stairs and stepping stones
license: MIT, part of mpc
model:
  file: ../../models/biped.xml
feet:
  left: [{body: l_foot, geoms: [l_sole]}]
  right: [{body: r_foot, geoms: [r_sole]}]
base_body: pelvis
pushed_body: torso
# Hip pitch -a, knee 2a, ankle pitch -a with a = 0.70 rad.
standing_pose_rad:
  l_hip_pitch: -0.70
  l_knee: 1.4
  l_ankle_pitch: -0.70
  r_hip_pitch: -0.70
  r_knee: 1.4
  r_ankle_pitch: -0.70
wbc: {}
