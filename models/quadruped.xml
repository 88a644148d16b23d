<!--
  mpc quadruped: a 16 kg, 12-joint trotting robot, written for this project.

  Loaded by MuJoCo (simulation) and by pinocchio (pin.buildModelFromMJCF): one source of
  truth. Every body has an explicit <inertial> (no inertia from geoms).

  Units: SI (m, kg, s, N, N m, rad). Frames: x forward, y left, z up; at qpos0 the legs
  hang straight down. Legs fl, fr, rl, rr (front/rear, left/right), each with hip
  abduction (about x), hip pitch and knee (about y; the knee bends backward: knee angle
  < 0). Thigh and calf 0.20 m each; point-like feet (spheres of radius 0.02 m) with a
  site at the sphere's centre and a touch sensor around it.
  Total mass 16.0 kg (trunk 8.2, per leg 1.95: hip 0.7, thigh 1.0, calf with foot 0.25); the CoM height of
  the standing pose is measured by tests/multibody/test_model.py and listed in
  docs/mujoco.md.

  Collision as in biped.xml: robot geoms contype 0 / conaffinity 1, floor contype 1 /
  conaffinity 0: every robot geom touches the floor (a fall is any non-foot contact),
  none touches another robot geom.
-->
<mujoco model="mpc_quadruped">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.001" integrator="implicitfast" gravity="0 0 -9.81"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.65 0.78 0.92" rgb2="0.25 0.35 0.5"
             width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.72 0.74 0.76"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0"/>
    <material name="body" rgba="0.35 0.45 0.6 1"/>
    <material name="limb" rgba="0.55 0.6 0.68 1"/>
    <material name="foot" rgba="0.25 0.25 0.3 1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true" castshadow="false"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="0"
          friction="1.0 0.005 0.0001"/>

    <body name="trunk" pos="0 0 0.45">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="8.2" diaginertia="0.04 0.12 0.14"/>
      <geom name="trunk" type="box" size="0.2 0.08 0.05" material="body" contype="0" conaffinity="1"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <site name="push" pos="0 0 0" size="0.01"/>

      <!-- fl: hip abduction (x), hip pitch (y), knee (y) -->
      <body name="fl_hip" pos="0.190 0.050 0">
        <joint name="fl_hip_abd" axis="1 0 0" range="-0.5 0.8" damping="0.1" armature="0.01"/>
        <inertial pos="0 0.030 0" mass="0.7" diaginertia="0.0006 0.0008 0.0006"/>
        <geom name="fl_hip" type="cylinder" fromto="-0.04 0 0 0.04 0 0" size="0.045"
              material="limb" contype="0" conaffinity="1"/>
        <body name="fl_thigh" pos="0 0.060 0">
          <joint name="fl_hip_pitch" axis="0 1 0" range="-1.2 2.2" damping="0.1" armature="0.01"/>
          <inertial pos="0 0 -0.04" mass="1.0" diaginertia="0.005 0.005 0.0008"/>
          <geom name="fl_thigh" type="capsule" fromto="0 0 -0.02 0 0 -0.18" size="0.025"
                material="limb" contype="0" conaffinity="1"/>
          <body name="fl_calf" pos="0 0 -0.2">
            <joint name="fl_knee" axis="0 1 0" range="-2.7 -0.4" damping="0.1" armature="0.01"/>
            <inertial pos="0 0 -0.1" mass="0.25" diaginertia="0.001 0.001 0.00005"/>
            <geom name="fl_calf" type="capsule" fromto="0 0 -0.02 0 0 -0.17" size="0.015"
                  material="limb" contype="0" conaffinity="1"/>
            <geom name="fl_foot" type="sphere" pos="0 0 -0.2" size="0.02" material="foot"
                  contype="0" conaffinity="1" friction="1.0 0.005 0.0001"/>
            <site name="fl_foot" pos="0 0 -0.2" size="0.005"/>
            <site name="fl_touch" pos="0 0 -0.2" size="0.024"/>
          </body>
        </body>
      </body>
      <!-- fr: hip abduction (x), hip pitch (y), knee (y) -->
      <body name="fr_hip" pos="0.190 -0.050 0">
        <joint name="fr_hip_abd" axis="1 0 0" range="-0.8 0.5" damping="0.1" armature="0.01"/>
        <inertial pos="0 -0.030 0" mass="0.7" diaginertia="0.0006 0.0008 0.0006"/>
        <geom name="fr_hip" type="cylinder" fromto="-0.04 0 0 0.04 0 0" size="0.045"
              material="limb" contype="0" conaffinity="1"/>
        <body name="fr_thigh" pos="0 -0.060 0">
          <joint name="fr_hip_pitch" axis="0 1 0" range="-1.2 2.2" damping="0.1" armature="0.01"/>
          <inertial pos="0 0 -0.04" mass="1.0" diaginertia="0.005 0.005 0.0008"/>
          <geom name="fr_thigh" type="capsule" fromto="0 0 -0.02 0 0 -0.18" size="0.025"
                material="limb" contype="0" conaffinity="1"/>
          <body name="fr_calf" pos="0 0 -0.2">
            <joint name="fr_knee" axis="0 1 0" range="-2.7 -0.4" damping="0.1" armature="0.01"/>
            <inertial pos="0 0 -0.1" mass="0.25" diaginertia="0.001 0.001 0.00005"/>
            <geom name="fr_calf" type="capsule" fromto="0 0 -0.02 0 0 -0.17" size="0.015"
                  material="limb" contype="0" conaffinity="1"/>
            <geom name="fr_foot" type="sphere" pos="0 0 -0.2" size="0.02" material="foot"
                  contype="0" conaffinity="1" friction="1.0 0.005 0.0001"/>
            <site name="fr_foot" pos="0 0 -0.2" size="0.005"/>
            <site name="fr_touch" pos="0 0 -0.2" size="0.024"/>
          </body>
        </body>
      </body>
      <!-- rl: hip abduction (x), hip pitch (y), knee (y) -->
      <body name="rl_hip" pos="-0.190 0.050 0">
        <joint name="rl_hip_abd" axis="1 0 0" range="-0.5 0.8" damping="0.1" armature="0.01"/>
        <inertial pos="0 0.030 0" mass="0.7" diaginertia="0.0006 0.0008 0.0006"/>
        <geom name="rl_hip" type="cylinder" fromto="-0.04 0 0 0.04 0 0" size="0.045"
              material="limb" contype="0" conaffinity="1"/>
        <body name="rl_thigh" pos="0 0.060 0">
          <joint name="rl_hip_pitch" axis="0 1 0" range="-1.2 2.2" damping="0.1" armature="0.01"/>
          <inertial pos="0 0 -0.04" mass="1.0" diaginertia="0.005 0.005 0.0008"/>
          <geom name="rl_thigh" type="capsule" fromto="0 0 -0.02 0 0 -0.18" size="0.025"
                material="limb" contype="0" conaffinity="1"/>
          <body name="rl_calf" pos="0 0 -0.2">
            <joint name="rl_knee" axis="0 1 0" range="-2.7 -0.4" damping="0.1" armature="0.01"/>
            <inertial pos="0 0 -0.1" mass="0.25" diaginertia="0.001 0.001 0.00005"/>
            <geom name="rl_calf" type="capsule" fromto="0 0 -0.02 0 0 -0.17" size="0.015"
                  material="limb" contype="0" conaffinity="1"/>
            <geom name="rl_foot" type="sphere" pos="0 0 -0.2" size="0.02" material="foot"
                  contype="0" conaffinity="1" friction="1.0 0.005 0.0001"/>
            <site name="rl_foot" pos="0 0 -0.2" size="0.005"/>
            <site name="rl_touch" pos="0 0 -0.2" size="0.024"/>
          </body>
        </body>
      </body>
      <!-- rr: hip abduction (x), hip pitch (y), knee (y) -->
      <body name="rr_hip" pos="-0.190 -0.050 0">
        <joint name="rr_hip_abd" axis="1 0 0" range="-0.8 0.5" damping="0.1" armature="0.01"/>
        <inertial pos="0 -0.030 0" mass="0.7" diaginertia="0.0006 0.0008 0.0006"/>
        <geom name="rr_hip" type="cylinder" fromto="-0.04 0 0 0.04 0 0" size="0.045"
              material="limb" contype="0" conaffinity="1"/>
        <body name="rr_thigh" pos="0 -0.060 0">
          <joint name="rr_hip_pitch" axis="0 1 0" range="-1.2 2.2" damping="0.1" armature="0.01"/>
          <inertial pos="0 0 -0.04" mass="1.0" diaginertia="0.005 0.005 0.0008"/>
          <geom name="rr_thigh" type="capsule" fromto="0 0 -0.02 0 0 -0.18" size="0.025"
                material="limb" contype="0" conaffinity="1"/>
          <body name="rr_calf" pos="0 0 -0.2">
            <joint name="rr_knee" axis="0 1 0" range="-2.7 -0.4" damping="0.1" armature="0.01"/>
            <inertial pos="0 0 -0.1" mass="0.25" diaginertia="0.001 0.001 0.00005"/>
            <geom name="rr_calf" type="capsule" fromto="0 0 -0.02 0 0 -0.17" size="0.015"
                  material="limb" contype="0" conaffinity="1"/>
            <geom name="rr_foot" type="sphere" pos="0 0 -0.2" size="0.02" material="foot"
                  contype="0" conaffinity="1" friction="1.0 0.005 0.0001"/>
            <site name="rr_foot" pos="0 0 -0.2" size="0.005"/>
            <site name="rr_touch" pos="0 0 -0.2" size="0.024"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Torque motors; limits [N m] of a 16 kg quadruped's hip and knee drives. -->
    <motor name="fl_hip_abd" joint="fl_hip_abd" ctrlrange="-30 30"/>
    <motor name="fl_hip_pitch" joint="fl_hip_pitch" ctrlrange="-30 30"/>
    <motor name="fl_knee" joint="fl_knee" ctrlrange="-45 45"/>
    <motor name="fr_hip_abd" joint="fr_hip_abd" ctrlrange="-30 30"/>
    <motor name="fr_hip_pitch" joint="fr_hip_pitch" ctrlrange="-30 30"/>
    <motor name="fr_knee" joint="fr_knee" ctrlrange="-45 45"/>
    <motor name="rl_hip_abd" joint="rl_hip_abd" ctrlrange="-30 30"/>
    <motor name="rl_hip_pitch" joint="rl_hip_pitch" ctrlrange="-30 30"/>
    <motor name="rl_knee" joint="rl_knee" ctrlrange="-45 45"/>
    <motor name="rr_hip_abd" joint="rr_hip_abd" ctrlrange="-30 30"/>
    <motor name="rr_hip_pitch" joint="rr_hip_pitch" ctrlrange="-30 30"/>
    <motor name="rr_knee" joint="rr_knee" ctrlrange="-45 45"/>
  </actuator>

  <sensor>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <touch name="fl_touch" site="fl_touch"/>
    <touch name="fr_touch" site="fr_touch"/>
    <touch name="rl_touch" site="rl_touch"/>
    <touch name="rr_touch" site="rr_touch"/>
  </sensor>
</mujoco>
