<?xml version="1.0"?>
<!-- Test robot "hexapod": nothing like LittleDog, so that nothing in legik's core is
     LittleDog-specific. Six legs around a hexagonal body; each leg has a coxa yaw joint on a
     rotated origin, a femur and a tibia joint with an oblique axis; legs 1 and 4 end in a
     prismatic (telescopic) joint; every foot is a massive link on a fixed joint (merged into
     its parent for mass); "imu" is a massless link (no <inertial>) on a fixed joint. -->
<robot name="hexapod">
  <link name="torso">
    <inertial>
      <origin xyz="0.01 -0.005 0.02" rpy="0.1 0 0.2"/>
      <mass value="3.2"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="-0.0005" izz="0.045"/>
    </inertial>
  </link>
  <joint name="imu_mount" type="fixed">
    <parent link="torso"/>
    <child link="imu"/>
    <origin xyz="0.05 0 0.04" rpy="0 0.3 0"/>
  </joint>
  <link name="imu"/>

  <joint name="leg0_coxa" type="revolute">
    <parent link="torso"/>
    <child link="leg0_coxa_link"/>
    <origin xyz="0.13856 0.06000 -0.01" rpy="0 0 0.523599"/>
    <axis xyz="0 1e200 1e200"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="6"/>
  </joint>
  <link name="leg0_coxa_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="leg0_femur" type="revolute">
    <parent link="leg0_coxa_link"/>
    <child link="leg0_femur_link"/>
    <origin xyz="0.045 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="8" velocity="6"/>
  </joint>
  <link name="leg0_femur_link">
    <inertial>
      <origin xyz="0.05 0 -0.005" rpy="0 0.4 0"/>
      <mass value="0.15"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-04" iyz="0" izz="2e-04"/>
    </inertial>
  </link>
  <joint name="leg0_tibia" type="revolute">
    <parent link="leg0_femur_link"/>
    <child link="leg0_tibia_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="0.5" effort="6" velocity="6"/>
  </joint>
  <link name="leg0_tibia_link">
    <inertial>
      <origin xyz="0.01 0 -0.06"/>
      <mass value="0.11"/>
      <inertia ixx="1.5e-04" ixy="0" ixz="1e-05" iyy="1.5e-04" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="leg0_foot_mount" type="fixed">
    <parent link="leg0_tibia_link"/>
    <child link="leg0_foot"/>
    <origin xyz="0 0 -0.12" rpy="0.3 0 0"/>
  </joint>
  <link name="leg0_foot">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.03"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
  </link>

  <joint name="leg1_coxa" type="revolute">
    <parent link="torso"/>
    <child link="leg1_coxa_link"/>
    <origin xyz="0.00000 0.12000 -0.01" rpy="0 0 1.570796"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="6"/>
  </joint>
  <link name="leg1_coxa_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="leg1_femur" type="revolute">
    <parent link="leg1_coxa_link"/>
    <child link="leg1_femur_link"/>
    <origin xyz="0.045 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="8" velocity="6"/>
  </joint>
  <link name="leg1_femur_link">
    <inertial>
      <origin xyz="0.05 0 -0.005" rpy="0 0.4 0"/>
      <mass value="0.15"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-04" iyz="0" izz="2e-04"/>
    </inertial>
  </link>
  <joint name="leg1_tibia" type="revolute">
    <parent link="leg1_femur_link"/>
    <child link="leg1_tibia_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="0.5" effort="6" velocity="6"/>
  </joint>
  <link name="leg1_tibia_link">
    <inertial>
      <origin xyz="0.01 0 -0.06"/>
      <mass value="0.11"/>
      <inertia ixx="1.5e-04" ixy="0" ixz="1e-05" iyy="1.5e-04" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="leg1_slide" type="prismatic">
    <parent link="leg1_tibia_link"/>
    <child link="leg1_shank"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0.1 0 -1"/>
    <limit lower="-0.03" upper="0.05" effort="20" velocity="0.5"/>
  </joint>
  <link name="leg1_shank">
    <inertial>
      <origin xyz="0 0 -0.02"/>
      <mass value="0.04"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="leg1_foot_mount" type="fixed">
    <parent link="leg1_shank"/>
    <child link="leg1_foot"/>
    <origin xyz="0 0 -0.05" rpy="0.3 0 0"/>
  </joint>
  <link name="leg1_foot">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.03"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
  </link>

  <joint name="leg2_coxa" type="continuous">
    <parent link="torso"/>
    <child link="leg2_coxa_link"/>
    <origin xyz="-0.13856 0.06000 -0.01" rpy="0 0 2.617994"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="6"/>
  </joint>
  <link name="leg2_coxa_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="leg2_femur" type="revolute">
    <parent link="leg2_coxa_link"/>
    <child link="leg2_femur_link"/>
    <origin xyz="0.045 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="8" velocity="6"/>
  </joint>
  <link name="leg2_femur_link">
    <inertial>
      <origin xyz="0.05 0 -0.005" rpy="0 0.4 0"/>
      <mass value="0.15"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-04" iyz="0" izz="2e-04"/>
    </inertial>
  </link>
  <joint name="leg2_tibia" type="revolute">
    <parent link="leg2_femur_link"/>
    <child link="leg2_tibia_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="0.5" effort="6" velocity="6"/>
  </joint>
  <link name="leg2_tibia_link">
    <inertial>
      <origin xyz="0.01 0 -0.06"/>
      <mass value="0.11"/>
      <inertia ixx="1.5e-04" ixy="0" ixz="1e-05" iyy="1.5e-04" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="leg2_foot_mount" type="fixed">
    <parent link="leg2_tibia_link"/>
    <child link="leg2_foot"/>
    <origin xyz="0 0 -0.12" rpy="0.3 0 0"/>
  </joint>
  <link name="leg2_foot">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.03"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
  </link>

  <joint name="leg3_coxa" type="revolute">
    <parent link="torso"/>
    <child link="leg3_coxa_link"/>
    <origin xyz="-0.13856 -0.06000 -0.01" rpy="0 0 3.665191"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="6"/>
  </joint>
  <link name="leg3_coxa_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="leg3_femur" type="revolute">
    <parent link="leg3_coxa_link"/>
    <child link="leg3_femur_link"/>
    <origin xyz="0.045 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="8" velocity="6"/>
  </joint>
  <link name="leg3_femur_link">
    <inertial>
      <origin xyz="0.05 0 -0.005" rpy="0 0.4 0"/>
      <mass value="0.15"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-04" iyz="0" izz="2e-04"/>
    </inertial>
  </link>
  <joint name="leg3_tibia" type="revolute">
    <parent link="leg3_femur_link"/>
    <child link="leg3_tibia_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="0.5" effort="6" velocity="6"/>
  </joint>
  <link name="leg3_tibia_link">
    <inertial>
      <origin xyz="0.01 0 -0.06"/>
      <mass value="0.11"/>
      <inertia ixx="1.5e-04" ixy="0" ixz="1e-05" iyy="1.5e-04" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="leg3_foot_mount" type="fixed">
    <parent link="leg3_tibia_link"/>
    <child link="leg3_foot"/>
    <origin xyz="0 0 -0.12" rpy="0.3 0 0"/>
  </joint>
  <link name="leg3_foot">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.03"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
  </link>

  <joint name="leg4_coxa" type="revolute">
    <parent link="torso"/>
    <child link="leg4_coxa_link"/>
    <origin xyz="-0.00000 -0.12000 -0.01" rpy="0 0 4.712389"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="6"/>
  </joint>
  <link name="leg4_coxa_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="leg4_femur" type="revolute">
    <parent link="leg4_coxa_link"/>
    <child link="leg4_femur_link"/>
    <origin xyz="0.045 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="8" velocity="6"/>
  </joint>
  <link name="leg4_femur_link">
    <inertial>
      <origin xyz="0.05 0 -0.005" rpy="0 0.4 0"/>
      <mass value="0.15"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-04" iyz="0" izz="2e-04"/>
    </inertial>
  </link>
  <joint name="leg4_tibia" type="revolute">
    <parent link="leg4_femur_link"/>
    <child link="leg4_tibia_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="0.5" effort="6" velocity="6"/>
  </joint>
  <link name="leg4_tibia_link">
    <inertial>
      <origin xyz="0.01 0 -0.06"/>
      <mass value="0.11"/>
      <inertia ixx="1.5e-04" ixy="0" ixz="1e-05" iyy="1.5e-04" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="leg4_slide" type="prismatic">
    <parent link="leg4_tibia_link"/>
    <child link="leg4_shank"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0.1 0 -1"/>
    <limit lower="-0.03" upper="0.05" effort="20" velocity="0.5"/>
  </joint>
  <link name="leg4_shank">
    <inertial>
      <origin xyz="0 0 -0.02"/>
      <mass value="0.04"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="leg4_foot_mount" type="fixed">
    <parent link="leg4_shank"/>
    <child link="leg4_foot"/>
    <origin xyz="0 0 -0.05" rpy="0.3 0 0"/>
  </joint>
  <link name="leg4_foot">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.03"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
  </link>

  <joint name="leg5_coxa" type="revolute">
    <parent link="torso"/>
    <child link="leg5_coxa_link"/>
    <origin xyz="0.13856 -0.06000 -0.01" rpy="0 0 5.759587"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="8" velocity="6"/>
  </joint>
  <link name="leg5_coxa_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="leg5_femur" type="revolute">
    <parent link="leg5_coxa_link"/>
    <child link="leg5_femur_link"/>
    <origin xyz="0.045 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="8" velocity="6"/>
  </joint>
  <link name="leg5_femur_link">
    <inertial>
      <origin xyz="0.05 0 -0.005" rpy="0 0.4 0"/>
      <mass value="0.15"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-04" iyz="0" izz="2e-04"/>
    </inertial>
  </link>
  <joint name="leg5_tibia" type="revolute">
    <parent link="leg5_femur_link"/>
    <child link="leg5_tibia_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="0.5" effort="6" velocity="6"/>
  </joint>
  <link name="leg5_tibia_link">
    <inertial>
      <origin xyz="0.01 0 -0.06"/>
      <mass value="0.11"/>
      <inertia ixx="1.5e-04" ixy="0" ixz="1e-05" iyy="1.5e-04" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="leg5_foot_mount" type="fixed">
    <parent link="leg5_tibia_link"/>
    <child link="leg5_foot"/>
    <origin xyz="0 0 -0.12" rpy="0.3 0 0"/>
  </joint>
  <link name="leg5_foot">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.03"/>
      <inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="3e-06"/>
    </inertial>
  </link>
</robot>
