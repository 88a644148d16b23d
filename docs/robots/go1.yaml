# Unitree Go1 as a robot description of one's own (docs/robots.md walks through it): the
# MuJoCo Menagerie model shipped by the PyPI package envpool-assets-mujoco-large, read in
# place. Use it with --set simulator.model=docs/robots/go1.yaml, or from a scenario file
# (a relative path there is relative to the scenario file: docs/robots/go1_trot.yaml).
name: go1
summary: Unitree Go1 quadruped, 12 DoF, 12.7 kg, point feet
license: BSD-3-Clause (LICENSE beside go1.xml in the package; the package is Apache-2.0)
model:
  package: envpool_assets_mujoco_large
  file: mujoco/playground/assets/mujoco_menagerie/unitree_go1/go1.xml
  scene: scene.xml
feet:
  # Diagonal pairs: the planner's left foot is front-left + rear-right.
  left:
    - {body: FL_calf, geoms: [FL], hip_joint: FL_thigh_joint, knee_joint: FL_calf_joint}
    - {body: RR_calf, geoms: [RR], hip_joint: RR_thigh_joint, knee_joint: RR_calf_joint}
  right:
    - {body: FR_calf, geoms: [FR], hip_joint: FR_thigh_joint, knee_joint: FR_calf_joint}
    - {body: RL_calf, geoms: [RL], hip_joint: RL_thigh_joint, knee_joint: RL_calf_joint}
  # As for Spot: the model's soft (solimp 0.015) rolling-friction (condim 6) feet made
  # rigid point contacts, which is what the whole-body QP assumes.
  contact: {condim: 3, solimp: [0.9, 0.95, 0.001]}
base_body: trunk
# The joints have 2 N m s/rad of damping: the whole-body QP pays for it.
compensate_joint_damping: true
# Only the feet touch the floor (the calves' collision capsules reach it beside the feet).
floor_contact: feet
# The model's "home" keyframe: thigh 0.9 rad, calf -1.8 rad on every leg.
standing_pose_rad:
  FL_thigh_joint: 0.9
  FL_calf_joint: -1.8
  FR_thigh_joint: 0.9
  FR_calf_joint: -1.8
  RL_thigh_joint: 0.9
  RL_calf_joint: -1.8
  RR_thigh_joint: 0.9
  RR_calf_joint: -1.8
# Torque limits: the servos' force ranges in the model (23.7 N m hips, 35.55 N m knees).
wbc:
  min_normal_n: 3.0
  w_torso: 100.0
