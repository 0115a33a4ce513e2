<!--
  A Digit-like biped for SZN-MPC (our own model; public Digit v3 facts, not Agility's files).

  Serial-chain simplification: no closed loops, no springs. Torso with lumped arms on a free
  joint; per leg hip roll -> hip yaw -> hip pitch -> knee -> ankle pitch -> ankle roll; box feet
  (0.235 x 0.08 m) that touch the ground only through four corner spheres.
  Units: SI (m, kg, s, rad, N m). Frame: x forward, y left, z up; base_link is the pelvis at
  the hip pitch axes (0.88 m above the ground when standing).
  Mass: torso 34 kg + 2 x 7 kg legs = 48 kg; standing CoM about 0.95 m (Digit: ~48 kg, ~0.95 m).
  Joint signs (right-hand rule about the axis): hip/ankle pitch and knee about +y, so a
  positive hip pitch swings the leg backward and a positive knee folds the shin backward.
  Torque limits: hip roll / yaw / pitch / knee 126.7 / 79.2 / 216.9 / 231.3 N m, ankle 42 N m.
  armature: reflected motor rotor inertia [kg m^2].
-->
<mujoco model="digit_like">
  <compiler angle="radian" autolimits="true"/>
  <!-- 2 kHz physics; implicitfast + Newton + elliptic cones are stable for this contact set -->
  <option timestep="0.0005" integrator="implicitfast" solver="Newton" cone="elliptic"
          iterations="50" ls_iterations="20"/>

  <default>
    <joint damping="1.0" frictionloss="0.2"/>
    <geom contype="0" conaffinity="0" rgba="0.55 0.6 0.7 1"/>
    <motor ctrllimited="true"/>
    <default class="sole">
      <!-- condim 4 (torsional friction) and friction 1.0: no slipping at 0.4 s steps -->
      <geom type="sphere" size="0.01" contype="2" conaffinity="1" condim="4"
            friction="1.0 0.02 0.0001" solref="0.005 1" rgba="0.2 0.2 0.2 1"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.85 0.85 0.85" rgb2="0.7 0.7 0.7"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="1"
          condim="4" friction="1.0 0.02 0.0001"/>

    <body name="base_link" pos="0 0 0.88">
      <freejoint name="root"/>
      <!-- torso, battery, head and both arms lumped: CoM 0.22 m above the hips -->
      <inertial pos="0 0 0.22" mass="34" diaginertia="1.05 0.95 0.60"/>
      <geom name="torso" type="box" size="0.12 0.15 0.25" pos="0 0 0.25" contype="2"
            conaffinity="1"/>
      <geom name="left_arm" type="capsule" fromto="0 0.2 0.45 0.05 0.22 0.1" size="0.04"/>
      <geom name="right_arm" type="capsule" fromto="0 -0.2 0.45 0.05 -0.22 0.1" size="0.04"/>
      <site name="imu" pos="0 0 0.1"/>

      <body name="left_hip_roll_link" pos="0 0.12 0">
        <joint name="left_hip_roll" axis="1 0 0" range="-0.35 0.6" armature="0.17"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.002 0.002 0.002"/>
        <body name="left_hip_yaw_link">
          <joint name="left_hip_yaw" axis="0 0 1" range="-0.7 0.7" armature="0.07"/>
          <inertial pos="0 0 0" mass="0.8" diaginertia="0.002 0.002 0.002"/>
          <body name="left_thigh">
            <joint name="left_hip_pitch" axis="0 1 0" range="-1.4 1.0" armature="0.12"/>
            <inertial pos="0 0 -0.18" mass="3.2" diaginertia="0.06 0.06 0.006"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.045"/>
            <body name="left_shin" pos="0 0 -0.45">
              <joint name="left_knee" axis="0 1 0" range="0.05 2.3" armature="0.12"/>
              <inertial pos="0 0 -0.2" mass="1.5" diaginertia="0.025 0.025 0.002"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.035"/>
              <body name="left_ankle_link" pos="0 0 -0.45">
                <joint name="left_ankle_pitch" axis="0 1 0" range="-1.0 1.0" armature="0.036"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0003 0.0003 0.0003"/>
                <body name="left_foot_link">
                  <joint name="left_ankle_roll" axis="1 0 0" range="-0.5 0.5" armature="0.036"/>
                  <inertial pos="0.03 0 -0.03" mass="0.5" diaginertia="0.0005 0.0025 0.0028"/>
                  <geom type="box" size="0.1175 0.04 0.012" pos="0.03 0 -0.028"/>
                  <geom class="sole" pos="0.1375 0.03 -0.04"/>
                  <geom class="sole" pos="0.1375 -0.03 -0.04"/>
                  <geom class="sole" pos="-0.0775 0.03 -0.04"/>
                  <geom class="sole" pos="-0.0775 -0.03 -0.04"/>
                  <!-- the foot frame: on the sole, straight below the ankle -->
                  <site name="left_foot" pos="0 0 -0.05"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <body name="right_hip_roll_link" pos="0 -0.12 0">
        <joint name="right_hip_roll" axis="1 0 0" range="-0.6 0.35" armature="0.17"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.002 0.002 0.002"/>
        <body name="right_hip_yaw_link">
          <joint name="right_hip_yaw" axis="0 0 1" range="-0.7 0.7" armature="0.07"/>
          <inertial pos="0 0 0" mass="0.8" diaginertia="0.002 0.002 0.002"/>
          <body name="right_thigh">
            <joint name="right_hip_pitch" axis="0 1 0" range="-1.4 1.0" armature="0.12"/>
            <inertial pos="0 0 -0.18" mass="3.2" diaginertia="0.06 0.06 0.006"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.045"/>
            <body name="right_shin" pos="0 0 -0.45">
              <joint name="right_knee" axis="0 1 0" range="0.05 2.3" armature="0.12"/>
              <inertial pos="0 0 -0.2" mass="1.5" diaginertia="0.025 0.025 0.002"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.45" size="0.035"/>
              <body name="right_ankle_link" pos="0 0 -0.45">
                <joint name="right_ankle_pitch" axis="0 1 0" range="-1.0 1.0" armature="0.036"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0003 0.0003 0.0003"/>
                <body name="right_foot_link">
                  <joint name="right_ankle_roll" axis="1 0 0" range="-0.5 0.5" armature="0.036"/>
                  <inertial pos="0.03 0 -0.03" mass="0.5" diaginertia="0.0005 0.0025 0.0028"/>
                  <geom type="box" size="0.1175 0.04 0.012" pos="0.03 0 -0.028"/>
                  <geom class="sole" pos="0.1375 0.03 -0.04"/>
                  <geom class="sole" pos="0.1375 -0.03 -0.04"/>
                  <geom class="sole" pos="-0.0775 0.03 -0.04"/>
                  <geom class="sole" pos="-0.0775 -0.03 -0.04"/>
                  <site name="right_foot" pos="0 0 -0.05"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="left_hip_roll" joint="left_hip_roll" ctrlrange="-126.7 126.7"/>
    <motor name="left_hip_yaw" joint="left_hip_yaw" ctrlrange="-79.2 79.2"/>
    <motor name="left_hip_pitch" joint="left_hip_pitch" ctrlrange="-216.9 216.9"/>
    <motor name="left_knee" joint="left_knee" ctrlrange="-231.3 231.3"/>
    <motor name="left_ankle_pitch" joint="left_ankle_pitch" ctrlrange="-42 42"/>
    <motor name="left_ankle_roll" joint="left_ankle_roll" ctrlrange="-42 42"/>
    <motor name="right_hip_roll" joint="right_hip_roll" ctrlrange="-126.7 126.7"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw" ctrlrange="-79.2 79.2"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch" ctrlrange="-216.9 216.9"/>
    <motor name="right_knee" joint="right_knee" ctrlrange="-231.3 231.3"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch" ctrlrange="-42 42"/>
    <motor name="right_ankle_roll" joint="right_ankle_roll" ctrlrange="-42 42"/>
  </actuator>

  <sensor>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
  </sensor>
</mujoco>
