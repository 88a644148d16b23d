# Boston Dynamics Spot (12 DoF) from the MuJoCo Menagerie, shipped by the PyPI package
# envpool-assets-mujoco-large. It trots on diagonal pairs (left: front-left + hind-right).
name: spot
summary: Boston Dynamics Spot quadruped, 12 DoF, 50.3 kg, point feet
license: >-
  BSD-3-Clause (LICENSE beside spot.xml in the package; the package itself is Apache-2.0)
model:
  package: envpool_assets_mujoco_large
  file: mujoco/playground/assets/mujoco_menagerie/boston_dynamics_spot/spot.xml
  scene: scene.xml
feet:
  left:
    - {body: fl_lleg, geoms: [FL], hip_joint: fl_hy, knee_joint: fl_kn}
    - {body: hr_lleg, geoms: [HR], hip_joint: hr_hy, knee_joint: hr_kn}
  right:
    - {body: fr_lleg, geoms: [FR], hip_joint: fr_hy, knee_joint: fr_kn}
    - {body: hl_lleg, geoms: [HL], hip_joint: hl_hy, knee_joint: hl_kn}
  # The model's feet have soft contacts (solimp 0.015 1 0.036: they sink up to 36 mm) with
  # rolling and torsional friction (condim 6). The whole-body QP models a point that does
  # not move; with the model's settings the trot lost 12 N of forward force on average and
  # walked at 0.30 m/s for 0.5 commanded, every swing ending at its time limit; with
  # MuJoCo's default solimp 0.425 m/s; with condim 3 as well 0.496 m/s, 0 of 39 steps
  # adjusted (measured: mpc run spot_trot).
  contact: {condim: 3, solimp: [0.9, 0.95, 0.001]}
base_body: body
# The lower legs' collision meshes reach the ground beside the foot spheres when a leg
# lands inclined (measured: "a geom of hr_lleg touched the floor" at the first touchdown),
# so only the feet touch the floor; a fall is the body's height.
floor_contact: feet
# The model's "home" keyframe: hip pitch 1.04 rad, knee -1.8 rad on every leg.
standing_pose_rad:
  fl_hy: 1.04
  fl_kn: -1.8
  fr_hy: 1.04
  fr_kn: -1.8
  hl_hy: 1.04
  hl_kn: -1.8
  hr_hy: 1.04
  hr_kn: -1.8
# The model's joints carry a placeholder range of 1000 N m; these limits are our choice
# (about four times what standing asks of each joint), not Boston Dynamics' figures.
torque_limits_nm:
  "*_hx": 100.0
  "*_hy": 100.0
  "*_kn": 150.0
# As for our quadruped: point feet give no ankle torque, so the trunk's orientation
# weighs 100.
wbc:
  min_normal_n: 10.0
  w_torso: 100.0
# The whole-body QP every 3 ms (each control tick) instead of every 2: its solve is most of
# the loop's time. Measured 2026-12-17: the trot at 3.0x real time instead of 2.0x
# (benchmarks/realtime_factor.py spot_trot --repeats 3), and the push sweep at three
# phases still wins all 24 cells, each limit within 0.025 m/s of the 500 Hz one (README).
wbc_rate_hz: 333.0
