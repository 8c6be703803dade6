<?xml version="1.0"?>
<!-- A quadruped as Drake writes URDFs, for testing that legik reads them (issue 11): LittleDog's
     masses and lengths (robots/littledog/littledog.urdf) in Drake's dialect. It has what urdfdom
     refuses or ignores: capsule collision geometry, joint limits without effort or velocity
     (the torque limits are in drakedog.robot.json), Drake's drake: namespace (rotor inertia,
     a collision filter group), and top-level <frame> elements for the feet. -->
<robot name="drakedog" xmlns:drake="http://drake.mit.edu">
  <link name="body">
    <visual><geometry><box size="0.24 0.1 0.05"/></geometry></visual>
    <collision><geometry><capsule radius="0.025" length="0.2"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.001625" ixy="0" ixz="0" iyy="0.009178" iyz="0" izz="0.008794"/>
    </inertial>
  </link>

  <!-- FL leg -->
  <joint name="fl_hip_roll" type="revolute">
    <parent link="body"/>
    <child link="fl_hip"/>
    <origin xyz="0.101 0.03625 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6"/>
  </joint>
  <link name="fl_hip">
    <visual><geometry><sphere radius="0.012"/></geometry></visual>
    <inertial>
      <origin xyz="0 0.0029 0"/>
      <mass value="0.0623"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="fl_hip_pitch" type="revolute">
    <parent link="fl_hip"/>
    <child link="fl_upper"/>
    <origin xyz="0 0.0236 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="2.4"/>
  </joint>
  <link name="fl_upper">
    <visual><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></visual>
    <collision><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0166"/>
      <mass value="0.1279"/>
      <inertia ixx="8.2e-05" ixy="0" ixz="0" iyy="8.9e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="fl_knee" type="revolute">
    <drake:rotor_inertia value="1.5e-3"/>
    <parent link="fl_upper"/>
    <child link="fl_lower"/>
    <origin xyz="0 0 -0.0751" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="1.0"/>
  </joint>
  <link name="fl_lower">
    <visual><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></visual>
    <collision><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0202"/>
      <mass value="0.0464"/>
      <inertia ixx="3.8e-05" ixy="0" ixz="0" iyy="3.5e-05" iyz="0" izz="4e-06"/>
    </inertial>
  </link>

  <!-- FR leg -->
  <joint name="fr_hip_roll" type="revolute">
    <parent link="body"/>
    <child link="fr_hip"/>
    <origin xyz="0.101 -0.03625 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6"/>
  </joint>
  <link name="fr_hip">
    <visual><geometry><sphere radius="0.012"/></geometry></visual>
    <inertial>
      <origin xyz="0 -0.0029 0"/>
      <mass value="0.0623"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="fr_hip_pitch" type="revolute">
    <parent link="fr_hip"/>
    <child link="fr_upper"/>
    <origin xyz="0 -0.0236 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="2.4"/>
  </joint>
  <link name="fr_upper">
    <visual><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></visual>
    <collision><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0166"/>
      <mass value="0.1279"/>
      <inertia ixx="8.2e-05" ixy="0" ixz="0" iyy="8.9e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="fr_knee" type="revolute">
    <drake:rotor_inertia value="1.5e-3"/>
    <parent link="fr_upper"/>
    <child link="fr_lower"/>
    <origin xyz="0 0 -0.0751" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="1.0"/>
  </joint>
  <link name="fr_lower">
    <visual><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></visual>
    <collision><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0202"/>
      <mass value="0.0464"/>
      <inertia ixx="3.8e-05" ixy="0" ixz="0" iyy="3.5e-05" iyz="0" izz="4e-06"/>
    </inertial>
  </link>

  <!-- HL leg -->
  <joint name="hl_hip_roll" type="revolute">
    <parent link="body"/>
    <child link="hl_hip"/>
    <origin xyz="-0.101 0.03625 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6"/>
  </joint>
  <link name="hl_hip">
    <visual><geometry><sphere radius="0.012"/></geometry></visual>
    <inertial>
      <origin xyz="0 0.0029 0"/>
      <mass value="0.0623"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="hl_hip_pitch" type="revolute">
    <parent link="hl_hip"/>
    <child link="hl_upper"/>
    <origin xyz="0 0.0236 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="3.5"/>
  </joint>
  <link name="hl_upper">
    <visual><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></visual>
    <collision><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0166"/>
      <mass value="0.1279"/>
      <inertia ixx="8.2e-05" ixy="0" ixz="0" iyy="8.9e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="hl_knee" type="revolute">
    <drake:rotor_inertia value="1.5e-3"/>
    <parent link="hl_upper"/>
    <child link="hl_lower"/>
    <origin xyz="0 0 -0.0751" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="3.1"/>
  </joint>
  <link name="hl_lower">
    <visual><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></visual>
    <collision><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0202"/>
      <mass value="0.0464"/>
      <inertia ixx="3.8e-05" ixy="0" ixz="0" iyy="3.5e-05" iyz="0" izz="4e-06"/>
    </inertial>
  </link>

  <!-- HR leg -->
  <joint name="hr_hip_roll" type="revolute">
    <parent link="body"/>
    <child link="hr_hip"/>
    <origin xyz="-0.101 -0.03625 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6"/>
  </joint>
  <link name="hr_hip">
    <visual><geometry><sphere radius="0.012"/></geometry></visual>
    <inertial>
      <origin xyz="0 -0.0029 0"/>
      <mass value="0.0623"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="hr_hip_pitch" type="revolute">
    <parent link="hr_hip"/>
    <child link="hr_upper"/>
    <origin xyz="0 -0.0236 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="3.5"/>
  </joint>
  <link name="hr_upper">
    <visual><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></visual>
    <collision><origin xyz="0 0 -0.03755"/><geometry><capsule radius="0.008" length="0.0751"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0166"/>
      <mass value="0.1279"/>
      <inertia ixx="8.2e-05" ixy="0" ixz="0" iyy="8.9e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="hr_knee" type="revolute">
    <drake:rotor_inertia value="1.5e-3"/>
    <parent link="hr_upper"/>
    <child link="hr_lower"/>
    <origin xyz="0 0 -0.0751" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="3.1"/>
  </joint>
  <link name="hr_lower">
    <visual><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></visual>
    <collision><origin xyz="0 0 -0.045"/><geometry><capsule radius="0.008" length="0.09"/></geometry></collision>
    <inertial>
      <origin xyz="0 0 -0.0202"/>
      <mass value="0.0464"/>
      <inertia ixx="3.8e-05" ixy="0" ixz="0" iyy="3.5e-05" iyz="0" izz="4e-06"/>
    </inertial>
  </link>

  <!-- The feet: points on the lower legs (foot radius 0.0103 m). -->
  <frame name="front_left_foot" link="fl_lower" xyz="-0.0265 0 -0.0985" rpy="0 0 0"/>
  <frame name="front_right_foot" link="fr_lower" xyz="-0.0265 0 -0.0985" rpy="0 0 0"/>
  <frame name="hind_left_foot" link="hl_lower" xyz="0.0265 0 -0.0985" rpy="0 0 0"/>
  <frame name="hind_right_foot" link="hr_lower" xyz="0.0265 0 -0.0985" rpy="0 0 0"/>
  <drake:collision_filter_group name="legs_and_body">
    <drake:member link="body"/>
    <drake:member link="fl_upper"/>
    <drake:ignored_collision_filter_group name="legs_and_body"/>
  </drake:collision_filter_group>
</robot>
