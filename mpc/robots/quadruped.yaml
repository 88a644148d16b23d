# Our own 16 kg quadruped (models/quadruped.xml): 12 torque-controlled joints, point feet,
# trotting on diagonal pairs (left: front-left + rear-right; right: front-right + rear-left).
name: quadruped
summary: mpc's own 16 kg quadruped (12 DoF, torque motors, point feet)
license: MIT, part of mpc
model:
  file: ../../models/quadruped.xml
feet:
  left:
    - {body: fl_calf, geoms: [fl_foot], hip_joint: fl_hip_pitch, knee_joint: fl_knee}
    - {body: rr_calf, geoms: [rr_foot], hip_joint: rr_hip_pitch, knee_joint: rr_knee}
  right:
    - {body: fr_calf, geoms: [fr_foot], hip_joint: fr_hip_pitch, knee_joint: fr_knee}
    - {body: rl_calf, geoms: [rl_foot], hip_joint: rl_hip_pitch, knee_joint: rl_knee}
base_body: trunk
# Hip pitch +a, knee -2a with a = 0.8 rad: knees point backward, feet under the hips.
standing_pose_rad:
  fl_hip_pitch: 0.8
  fl_knee: -1.6
  fr_hip_pitch: 0.8
  fr_knee: -1.6
  rl_hip_pitch: 0.8
  rl_knee: -1.6
  rr_hip_pitch: 0.8
  rr_knee: -1.6
# About 40-80 N per foot, so less least normal force than the biped's soles; the trunk is
# half the mass and point feet give no ankle torque, so its orientation weighs 100 (at 0.1
# the trunk rolled and yawed up to 0.17 rad after a push and the trot never settled).
wbc:
  min_normal_n: 5.0
  w_torso: 100.0
virtual_foot_m: 0.02
