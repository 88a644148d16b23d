# mpc's own biped (models/biped.xml) with the whole-body QP's CoP task on: the ground's
# CoP held on the commanded one (patent claim 6), where the shipped `biped` meets the
# commanded pivot as its centroidal moment pivot. The legs are a quarter of the mass and
# there are no arms, so the swing leg's angular momentum then moves the CoM instead of
# the CoP. Measured (docs/mujoco.md): the CoP within 1.9 cm of the command in single
# support (median), push limits at mid-swing summed 5.84 against biped's 5.70 m/s; but
# a forward push's CP return is slower at the second step and stand_push takes 20
# capture steps where biped takes 8.
name: biped_cop
summary: mpc's own biped holding the ground's CoP on the command (CoP task, claim 6)
license: MIT, part of mpc
model:
  file: ../../models/biped.xml
feet:
  left: [{body: l_foot, geoms: [l_sole]}]
  right: [{body: r_foot, geoms: [r_sole]}]
base_body: pelvis
pushed_body: torso
# As biped: hip pitch -a, knee 2a, ankle pitch -a with a = 0.5 rad.
standing_pose_rad:
  l_hip_pitch: -0.5
  l_knee: 1.0
  l_ankle_pitch: -0.5
  r_hip_pitch: -0.5
  r_knee: 1.0
  r_ankle_pitch: -0.5
# The CoP task's weight (its error in metres at the robot's weight) and its fade near the
# sole's edge (docs/mujoco.md).
wbc: {w_cop: 1000000.0, cop_fade_m: 0.02}
