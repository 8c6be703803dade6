<?xml version="1.0"?>
<!-- Test biped "bipedbot": a 34.4 kg humanoid, 1.16 m tall (headless), written for legik
     (docs/testbots.md has the design and the numbers the tests check). x forward, y left, z up.
     Pelvis (the floating base, 5 kg), a torso on a waist-yaw joint (9 kg with head, battery and
     computer), two 6-DoF legs (7.9 kg each; from the pelvis: hip yaw (z), hip roll (x), hip
     pitch (y), knee (y), ankle pitch (y), ankle roll (x); thigh and shank 0.30 m; hip roll and
     pitch axes intersect, as do the ankle's), two 3-DoF arms (2.3 kg each: shoulder pitch (y),
     shoulder roll (x), elbow (y)). The feet are flat: a 0.22 x 0.12 m sole plate whose corners
     are the contact points named in bipedbot.robot.json, 0.06 m below the ankle axes.
     Knees bend forward (knee in [0, 2.6] rad), elbows forward (elbow in [-2.5, 0] rad).
     Each link is one uniform solid (stated in its comment); its inertial block is that solid's
     mass, centre of mass and inertia about that centre, to 10 digits.
     Efforts: hip yaw 6m0, hip roll 90, hip pitch 120, knee 160, ankle pitch 60, ankle roll 40,
     waist 60, shoulders 30, elbows 20 N·m (a 47 kg Unitree H1 has 200-300 N·m at hip and knee,
     40 N·m at the ankles; scaled down to 34 kg and shorter legs). -->
<robot name="bipedbot">
  <link name="pelvis">
    <!-- solid box 0.14 x 0.26 x 0.12 m, 5 kg -->
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.03416666667" ixy="0" ixz="0" iyy="0.01416666667" iyz="0" izz="0.03633333333"/>
    </inertial>
  </link>

  <!-- torso: waist yaw -->
  <joint name="waist_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0.06"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="60" velocity="10"/>
  </joint>
  <link name="torso">
    <!-- solid box 0.18 x 0.30 x 0.34 m above the waist (with head, battery, computer), 9 kg -->
    <inertial>
      <origin xyz="0 0 0.17"/>
      <mass value="9"/>
      <inertia ixx="0.1542" ixy="0" ixz="0" iyy="0.111" iyz="0" izz="0.0918"/>
    </inertial>
  </link>

  <!-- left leg -->
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.09 -0.06"/>
    sai< xxyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="60" velocity="20"/>
  </joint>
  <link name="l_hip_yaw_link">
    <!-- hip-roll motor mounparent link="l_ankle_link"/>
    <child link="l_foot_link"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="40" velocity="14"/>
  </joint>
  <link name="l_foot_link">
    <!-- sole plate: solid box 0.2ertia ixx="0.004339583333" ixy="0" ixz="0" iyy="0.004339583333" iyz="0" izz="0.0006125"/>
    </inertial>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.22"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0" effort="20" velocity="15"/>
  </joint>
  <link name="l_forearm">
    <!-- solid cylinder r 0.03 m, 0.25 m from elbow to hand (hand included), 0.8 kg -->
    <inertial>
      <origin xyz="0 0 -0.125"/>
      <mass value="0.8"/>
      <inertia ixx="0.004346666667" ixy="0" ixz="0" iyy="0.004346666667" iyz="0" izz="0.00036"/>
    </inertial>
  </link>

  <!-- right arm -->
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="r_shoulder_link"/>
    <origin xyz="0 -0.18 0.28"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="30" velocity="15"/>
  </joint>
  <link name="r_shoulder_link">
    <!-- shoulder-roll motor: solid cylinder r 0.035 m, 0.06 m along y, 0.5 kg -->
    <inertial>
      <origin xyz="0 -0.03 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000303125" ixy="0" ixz="0" iyy="0.00030625" iyz="0" izz="0.000303125"/>
    </inertial>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_link"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 -0.06 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.8" upper="0.3" effort="30" velocity="15"/>
  </joint>
  <link name="r_upper_arm">
    <!-- solid cylinder r 0.035 m, 0.22 m from shoulder to elbow, 1 kg -->
    <inertial>
      <origin xyz="0 0 -0.11"/>
      <mass value="1"/>
      <inertia ixx="0.004339583333" ixy="0" ixz="0" iyy="0.004339583333" iyz="0" izz="0.0006125"/>
    </inertial>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.22"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0" effort="20" velocity="15"/>
  </joint>
  <link name="r_forearm">
    <!-- solid cylinder r 0.03 m, 0.25 m from elbow to hand (hand included), 0.8 kg -->
    <inertial>
      <origin xyz="0 0 -0.125"/>
      <mass value="0.8"/>
      <inertia ixx="0.004346666667" ixy="0" ixz="0" iyy="0.004346666667" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
</robot>
