<?xml version="1.0"?>
<!--
  Universal Robots UR5e, written for impnav from published tables (docs/arms-from-files.md has the
  sources and the conventions). Base link = UR's "Base" frame (DH frame 0); tool0 = the flange
  (DH frame 6, z out of the flange).

  Kinematics: UR's standard DH parameters (Universal Robots support article "DH Parameters for
  calculations of kinematics and dynamics"; d1 0.1625, a2 -0.425, a3 -0.3922, d4 0.1333,
  d5 0.0997, d6 0.0996 m), written in the link frames of UniversalRobots/
  Universal_Robots_ROS2_Description 2.4.5 (config/ur5e/default_kinematics.yaml, commit
  2221ec0f720fb1af99339eb891639b499b62f1da; BSD-3-Clause): link frame i sits on joint i, axis z.
  Limits: the same description's config/ur5e/joint_limits.yaml (+/-2 pi, the elbow +/-pi;
  180 deg/s; 150/150/150/28/28/28 N m, after the UR5e User Manual and UR's "Max. joint torques").
  Masses and centres of mass: UR's DH article (CoM in DH frame i), re-expressed in these link
  frames as in the ROS 2 description's config/ur5e/physical_parameters.yaml (PR #195).
  Inertia: UR publishes none for the UR5e. These are the ROS 2 description's cylinder
  approximations (physical_parameters.yaml, "generated using cylinder approximation"), which were
  computed for older masses, each scaled by (UR mass / mass it was computed for) so that tensor
  and mass belong together. An approximation.
  Base inertial: the ROS 2 description's base_mass 4.0 kg (it does not move).
  Collision geometry: mujoco_menagerie universal_robots_ur5e/ur5e.xml capsules M1-M9 (commit
  832d908f4acb54a3ea9d82eebe439c3fa8c3e4b8; BSD-3-Clause), re-expressed in these link frames and
  grown so that they enclose the UR visual meshes (menagerie's sit inside the links): radius +15 mm
  (shoulder), +27 mm (upper arm), +12 mm (forearm), +10 mm (wrists 1, 2), +4 mm (wrist 3), each
  capsule a cylinder and two spheres; plus a base cylinder r 0.076 m, z 0 .. 0.1 m.
-->
<robot name="ur5e">
  <link name="base">
    <!-- UR Base frame (DH frame 0) -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.00443333156" ixy="0" ixz="0" iyy="0.00443333156" iyz="0" izz="0.0072"/>
    </inertial>
    <collision name="base_cylinder"><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.076" length="0.1"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 -0.02561" rpy="0 0 0"/>
      <mass value="3.761"/>
      <inertia ixx="0.010436775" ixy="0" ixz="0" iyy="0.010436775" iyz="0" izz="0.006769799999999999"/>
    </inertial>
    <collision name="M1_cylinder"><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.12000000000000001"/></geometry></collision>
    <collision name="M1_sphere0"><origin xyz="0 0 -0.1"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision name="M1_sphere1"><origin xyz="0 0 0.02"/><geometry><sphere radius="0.075"/></geometry></collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 1.5707963267948966 0"/>
      <mass value="8.058"/>
      <inertia ixx="0.1285418875000032" ixy="0" ixz="0" iyy="0.1285418875000032" iyz="0" izz="0.014504399999999999"/>
    </inertial>
    <collision name="M2_cylinder"><origin xyz="0 0 0.098" rpy="0 3.141592653589793 0"/><geometry><cylinder radius="0.087" length="0.12"/></geometry></collision>
    <collision name="M2_sphere0"><origin xyz="0 0 0.158"/><geometry><sphere radius="0.087"/></geometry></collision>
    <collision name="M2_sphere1"><origin xyz="0 0 0.038"/><geometry><sphere radius="0.087"/></geometry></collision>
    <collision name="M3_cylinder"><origin xyz="-0.2 0 0.138" rpy="0 1.5707963267948966 3.141592653589793"/><geometry><cylinder radius="0.077" length="0.4"/></geometry></collision>
    <collision name="M3_sphere0"><origin xyz="0 0 0.138"/><geometry><sphere radius="0.077"/></geometry></collision>
    <collision name="M3_sphere1"><origin xyz="-0.4 0 0.138"/><geometry><sphere radius="0.077"/></geometry></collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.2422 0 0.0265" rpy="0 1.5707963267948966 0"/>
      <mass value="2.846"/>
      <inertia ixx="0.0390425758866625" ixy="0" ixz="0" iyy="0.0390425758866625" iyz="0" izz="0.0051228"/>
    </inertial>
    <collision name="M4_cylinder"><origin xyz="0 0 0.087" rpy="0 3.141592653589793 0"/><geometry><cylinder radius="0.067" length="0.12"/></geometry></collision>
    <collision name="M4_sphere0"><origin xyz="0 0 0.147"/><geometry><sphere radius="0.067"/></geometry></collision>
    <collision name="M4_sphere1"><origin xyz="0 0 0.027"/><geometry><sphere radius="0.067"/></geometry></collision>
    <collision name="M5_cylinder"><origin xyz="-0.2 0 0.007" rpy="0 1.5707963267948966 3.141592653589793"/><geometry><cylinder radius="0.05" length="0.38"/></geometry></collision>
    <collision name="M5_sphere0"><origin xyz="-0.01 0 0.007"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="M5_sphere1"><origin xyz="-0.39 0 0.007"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 -0.0018" rpy="0 0 0"/>
      <mass value="1.37"/>
      <inertia ixx="0.002877" ixy="0" ixz="0" iyy="0.002877" iyz="0" izz="0.002466"/>
    </inertial>
    <collision name="M6_cylinder"><origin xyz="0 0 -0.077" rpy="0 3.141592653589793 0"/><geometry><cylinder radius="0.05" length="0.13999999999999999"/></geometry></collision>
    <collision name="M6_sphere0"><origin xyz="0 0 -0.007"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="M6_sphere1"><origin xyz="0 0 -0.147"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.0997 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 -0.0018" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00273" ixy="0" ixz="0" iyy="0.00273" iyz="0" izz="0.0023399999999999996"/>
    </inertial>
    <collision name="M7_cylinder"><origin xyz="0 0 -0.0597" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></collision>
    <collision name="M7_sphere0"><origin xyz="0 0 -0.1197"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="M7_sphere1"><origin xyz="0 0 0.0003"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="M8_cylinder"><origin xyz="0 0.019999999999999997 0.0003" rpy="0 1.5707963267948966 -1.5707963267948966"/><geometry><cylinder radius="0.05" length="0.08"/></geometry></collision>
    <collision name="M8_sphere0"><origin xyz="0 0.06 0.0003"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="M8_sphere1"><origin xyz="0 -0.02 0.0003"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.0996 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 -0.001159" rpy="0 0 0"/>
      <mass value="0.365"/>
      <inertia ixx="0.00019212352916666016" ixy="0" ixz="0" iyy="0.00019212352916666016" iyz="0" izz="0.000256640625"/>
    </inertial>
    <collision name="M9"><origin xyz="0 0 -0.0189" rpy="0 3.141592653589793 0"/><geometry><cylinder radius="0.044" length="0.039999999999999994"/></geometry></collision>
  </link>
  <joint name="tool0_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool0">
    <!-- the flange: DH frame 6 -->
  </link>
</robot>
