# Our own 60 kg biped (models/biped.xml): 12 torque-controlled joints, box soles.
name: biped
summary: mpc's own 60 kg humanoid legs (12 DoF, torque motors, 22 x 10 cm box soles)
license: MIT, part of mpc
model:
  file: ../../models/biped.xml
feet:
  left: [{body: l_foot, geoms: [l_sole]}]
  right: [{body: r_foot, geoms: [r_sole]}]
base_body: pelvis
pushed_body: torso
# Knees bent: hip pitch -a, knee 2a, ankle pitch -a with a = 0.5 rad (feet under the hips,
# the knees away from their singular straight pose).
standing_pose_rad:
  l_hip_pitch: -0.5
  l_knee: 1.0
  l_ankle_pitch: -0.5
  r_hip_pitch: -0.5
  r_knee: 1.0
  r_ankle_pitch: -0.5
# The whole-body gains' defaults were tuned on this robot (docs/mujoco.md).
wbc: {}
