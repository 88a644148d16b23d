<!--
  mpc biped: a 60 kg, 12-joint humanoid lower body with a torso, written for this project.

  Loaded by MuJoCo (simulation) and by pinocchio (pin.buildModelFromMJCF: kinematics, CoM,
  Jacobians): one source of truth. Every body has an explicit <inertial> so both read the
  same masses and inertias (no inertia from geoms).

  Units: SI (m, kg, s, N, N m, rad). Frames: x forward, y left, z up; at qpos0 the robot
  stands straight with the soles on z = 0.
  Total mass 60.0 kg; leg length (hip pitch axis to ankle axis) 0.84 m; sole 0.22 x 0.10 m;
  ankle axis 0.07 m above the sole. CoM height and the rest are measured by
  tests/mujoco/test_model.py and listed in docs/mujoco.md.

  Collision: robot geoms have contype 0, conaffinity 1 and the floor contype 1,
  conaffinity 0: every robot geom touches the floor (a fall is any non-foot contact),
  none touches another robot geom.
-->
<mujoco model="mpc_biped">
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

    <body name="pelvis" pos="0 0 0.97">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="8.0" diaginertia="0.07 0.04 0.08"/>
      <geom name="pelvis" type="box" size="0.09 0.14 0.06" material="body" contype="0" conaffinity="1"/>
      <site name="imu" pos="0 0 0" size="0.01"/>

      <body name="torso" pos="0 0 0.26">
        <inertial pos="0 0 0.04" mass="21.6" diaginertia="0.55 0.45 0.25"/>
        <geom name="torso" type="box" size="0.1 0.16 0.2" pos="0 0 0.04" material="body"
              contype="0" conaffinity="1"/>
        <site name="push" pos="0 0 0.04" size="0.01"/>
      </body>

      <!-- left leg -->
      <body name="l_hip_yaw_link" pos="0 0.1 -0.06">
        <joint name="l_hip_yaw" axis="0 0 1" range="-0.6 0.6" damping="0.5" armature="0.05"/>
        <inertial pos="0 0 0" mass="1.5" diaginertia="0.003 0.003 0.003"/>
        <body name="l_hip_roll_link" pos="0 0 0">
          <joint name="l_hip_roll" axis="1 0 0" range="-0.5 0.7" damping="0.5" armature="0.05"/>
          <inertial pos="0 0 0" mass="1.5" diaginertia="0.003 0.003 0.003"/>
          <body name="l_thigh" pos="0 0 0">
            <joint name="l_hip_pitch" axis="0 1 0" range="-1.8 0.8" damping="0.5" armature="0.05"/>
            <inertial pos="0 0 -0.17" mass="7.0" diaginertia="0.11 0.11 0.015"/>
            <geom name="l_thigh" type="capsule" fromto="0 0 -0.03 0 0 -0.39" size="0.055"
                  material="limb" contype="0" conaffinity="1"/>
            <body name="l_shin" pos="0 0 -0.42">
              <joint name="l_knee" axis="0 1 0" range="0 2.3" damping="0.5" armature="0.05"/>
              <inertial pos="0 0 -0.18" mass="3.5" diaginertia="0.05 0.05 0.005"/>
              <geom name="l_shin" type="capsule" fromto="0 0 -0.03 0 0 -0.39" size="0.045"
                    material="limb" contype="0" conaffinity="1"/>
              <body name="l_ankle_link" pos="0 0 -0.42">
                <joint name="l_ankle_pitch" axis="0 1 0" range="-0.9 0.7" damping="0.3" armature="0.03"/>
                <inertial pos="0 0 0" mass="0.5" diaginertia="0.0005 0.0005 0.0005"/>
                <body name="l_foot" pos="0 0 0">
                  <joint name="l_ankle_roll" axis="1 0 0" range="-0.4 0.4" damping="0.3" armature="0.03"/>
                  <inertial pos="0.02 0 -0.05" mass="1.2" diaginertia="0.0015 0.005 0.006"/>
                  <geom name="l_sole" type="box" size="0.11 0.05 0.02" pos="0.02 0 -0.05"
                        material="foot" contype="0" conaffinity="1" friction="1.0 0.005 0.0001"/>
                  <site name="l_sole" pos="0.02 0 -0.07" size="0.11 0.05 0.005" type="box"/>
                  <site name="l_touch" pos="0.02 0 -0.06" size="0.115 0.055 0.02" type="box"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg -->
      <body name="r_hip_yaw_link" pos="0 -0.1 -0.06">
        <joint name="r_hip_yaw" axis="0 0 1" range="-0.6 0.6" damping="0.5" armature="0.05"/>
        <inertial pos="0 0 0" mass="1.5" diaginertia="0.003 0.003 0.003"/>
        <body name="r_hip_roll_link" pos="0 0 0">
          <joint name="r_hip_roll" axis="1 0 0" range="-0.7 0.5" damping="0.5" armature="0.05"/>
          <inertial pos="0 0 0" mass="1.5" diaginertia="0.003 0.003 0.003"/>
          <body name="r_thigh" pos="0 0 0">
            <joint name="r_hip_pitch" axis="0 1 0" range="-1.8 0.8" damping="0.5" armature="0.05"/>
            <inertial pos="0 0 -0.17" mass="7.0" diaginertia="0.11 0.11 0.015"/>
            <geom name="r_thigh" type="capsule" fromto="0 0 -0.03 0 0 -0.39" size="0.055"
                  material="limb" contype="0" conaffinity="1"/>
            <body name="r_shin" pos="0 0 -0.42">
              <joint name="r_knee" axis="0 1 0" range="0 2.3" damping="0.5" armature="0.05"/>
              <inertial pos="0 0 -0.18" mass="3.5" diaginertia="0.05 0.05 0.005"/>
              <geom name="r_shin" type="capsule" fromto="0 0 -0.03 0 0 -0.39" size="0.045"
                    material="limb" contype="0" conaffinity="1"/>
              <body name="r_ankle_link" pos="0 0 -0.42">
                <joint name="r_ankle_pitch" axis="0 1 0" range="-0.9 0.7" damping="0.3" armature="0.03"/>
                <inertial pos="0 0 0" mass="0.5" diaginertia="0.0005 0.0005 0.0005"/>
                <body name="r_foot" pos="0 0 0">
                  <joint name="r_ankle_roll" axis="1 0 0" range="-0.4 0.4" damping="0.3" armature="0.03"/>
                  <inertial pos="0.02 0 -0.05" mass="1.2" diaginertia="0.0015 0.005 0.006"/>
                  <geom name="r_sole" type="box" size="0.11 0.05 0.02" pos="0.02 0 -0.05"
                        material="foot" contype="0" conaffinity="1" friction="1.0 0.005 0.0001"/>
                  <site name="r_sole" pos="0.02 0 -0.07" size="0.11 0.05 0.005" type="box"/>
                  <site name="r_touch" pos="0.02 0 -0.06" size="0.115 0.055 0.02" type="box"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Torque motors; limits [N m] of a 60 kg humanoid's hip/knee/ankle drives. -->
    <motor name="l_hip_yaw" joint="l_hip_yaw" ctrlrange="-80 80"/>
    <motor name="l_hip_roll" joint="l_hip_roll" ctrlrange="-150 150"/>
    <motor name="l_hip_pitch" joint="l_hip_pitch" ctrlrange="-200 200"/>
    <motor name="l_knee" joint="l_knee" ctrlrange="-250 250"/>
    <motor name="l_ankle_pitch" joint="l_ankle_pitch" ctrlrange="-120 120"/>
    <motor name="l_ankle_roll" joint="l_ankle_roll" ctrlrange="-60 60"/>
    <motor name="r_hip_yaw" joint="r_hip_yaw" ctrlrange="-80 80"/>
    <motor name="r_hip_roll" joint="r_hip_roll" ctrlrange="-150 150"/>
    <motor name="r_hip_pitch" joint="r_hip_pitch" ctrlrange="-200 200"/>
    <motor name="r_knee" joint="r_knee" ctrlrange="-250 250"/>
    <motor name="r_ankle_pitch" joint="r_ankle_pitch" ctrlrange="-120 120"/>
    <motor name="r_ankle_roll" joint="r_ankle_roll" ctrlrange="-60 60"/>
  </actuator>

  <sensor>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <touch name="l_touch" site="l_touch"/>
    <touch name="r_touch" site="r_touch"/>
    <force name="l_ankle_force" site="l_sole"/>
    <force name="r_ankle_force" site="r_sole"/>
  </sensor>
</mujoco>
