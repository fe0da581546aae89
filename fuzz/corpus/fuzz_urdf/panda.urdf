<?xml version="1.0"?>
<!--
  Franka Emika Panda (FER) with the Franka Hand, written for impnav from published tables
  (docs/arms-from-files.md has the sources and the conventions).

  Kinematics: Franka's Craig modified-DH table (frankaemika/docs, source/control_parameters.rst,
  commit 476a2ed2c1f457b87ba2fbb9213ebcd13825382d; Apache-2.0), written as URDF joint origins
  pos = (a_{i-1}, -sin(alpha_{i-1}) d_i, cos(alpha_{i-1}) d_i), rpy = (alpha_{i-1}, 0, 0), axis z:
  link frames = DH frames, as in franka_ros and mujoco_menagerie.
  Joint limits, velocity and torque limits: the same Franka docs, control-parameters-joint.csv.
  Dynamics of links 1-7: Gaz, Cognetti, Oliva, Robuffo Giordano, De Luca, "Dynamic Identification
  of the Franka Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based
  Optimization", IEEE RA-L 4(4):4147-4154, 2019, supplementary material Tables VIII and IX
  (column "p_hat (ours)"): CoM in DH frame i, inertia about the CoM with frame-i axes. The
  unidentifiable c1z is -0.04762 m as in franka_ros (any value gives the same joint torques).
  link0, hand and fingers: franka_ros franka_description robots/common/inertial.yaml (commit
  c11f000c2737acc22ed8dfeff40555b2644a4294; Apache-2.0).
  Hand: flange (link8) = link7 + 0.107 m along z; hand = flange RotZ(-pi/4); TCP = hand + 0.1034 m
  along z (franka_ros franka_robot.xacro / franka_hand.xacro). The finger joints are prismatic here
  as on the robot; impnav welds them at 0 (closed) because they are off the base -> TCP path.
  Collision geometry: franka_ros's capsules (franka_arm.xacro, franka_hand.xacro, utils.xacro at
  c11f000c; Apache-2.0) with the radii the published URDF generates, r0 + safety_distance 0.03,
  each capsule written as a cylinder and two spheres. The hand's lower capsule is grown from 0.07
  to 0.076 m so that it also encloses the hand's bottom corners (measured against the visual
  meshes: with that, links 1-7, the hand and the fingers lie inside the capsules).
-->
<robot name="panda">
  <link name="panda_link0">
    <!-- base; inertial from franka_ros inertial.yaml (it does not move) -->
    <inertial>
      <origin xyz="-0.041018 -0.00014 0.049974" rpy="0 0 0"/>
      <mass value="0.629769"/>
      <inertia ixx="0.00315" ixy="8.2904e-07" ixz="0.00015" iyy="0.00388" iyz="8.2299e-06" izz="0.004285"/>
    </inertial>
    <collision name="A1_cylinder"><origin xyz="-0.075 0 0.06" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.09" length="0.03"/></geometry></collision>
    <collision name="A1_sphere0"><origin xyz="-0.09 0 0.06"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision name="A1_sphere1"><origin xyz="-0.06 0 0.06"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0.003875 0.002081 -0.04762" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/>
    </inertial>
    <collision name="A2_cylinder"><origin xyz="0 0 -0.1915" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.28300000000000003"/></geometry></collision>
    <collision name="A2_sphere0"><origin xyz="0 0 -0.333"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision name="A2_sphere1"><origin xyz="0 0 -0.05"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/>
    </inertial>
    <collision name="A3_cylinder"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></collision>
    <collision name="A3_sphere0"><origin xyz="0 0 -0.06"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision name="A3_sphere1"><origin xyz="0 0 0.06"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 1.934941942652818e-17" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/>
    </inertial>
    <collision name="A4_cylinder"><origin xyz="0 0 -0.14500000000000002" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.15"/></geometry></collision>
    <collision name="A4_sphere0"><origin xyz="0 0 -0.22"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision name="A4_sphere1"><origin xyz="0 0 -0.07"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/>
    </inertial>
    <collision name="A5_cylinder"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></collision>
    <collision name="A5_sphere0"><origin xyz="0 0 -0.06"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision name="A5_sphere1"><origin xyz="0 0 0.06"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 2.3513218543629182e-17" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/>
    </inertial>
    <collision name="A6_cylinder"><origin xyz="0 0 -0.26" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.1"/></geometry></collision>
    <collision name="A6_sphere0"><origin xyz="0 0 -0.31"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision name="A6_sphere1"><origin xyz="0 0 -0.21"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision name="A7_cylinder"><origin xyz="0 0.08 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.14"/></geometry></collision>
    <collision name="A7_sphere0"><origin xyz="0 0.08 -0.2"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision name="A7_sphere1"><origin xyz="0 0.08 -0.06"/><geometry><sphere radius="0.055"/></geometry></collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/>
    </inertial>
    <collision name="A8_cylinder"><origin xyz="0 0 -0.030000000000000002" rpy="0 0 0"/><geometry><cylinder radius="0.08" length="0.08"/></geometry></collision>
    <collision name="A8_sphere0"><origin xyz="0 0 -0.07"/><geometry><sphere radius="0.08"/></geometry></collision>
    <collision name="A8_sphere1"><origin xyz="0 0 0.01"/><geometry><sphere radius="0.08"/></geometry></collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/>
    </inertial>
    <collision name="A9_cylinder"><origin xyz="0 0 0.010000000000000002" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.14"/></geometry></collision>
    <collision name="A9_sphere0"><origin xyz="0 0 -0.06"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision name="A9_sphere1"><origin xyz="0 0 0.08"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision name="A10_cylinder"><origin xyz="0.042426406871192854 0.04242640687119285 0.082" rpy="0 1.5707963267948966 0.7853981633974483"/><geometry><cylinder radius="0.06" length="0.010000000000000004"/></geometry></collision>
    <collision name="A10_sphere0"><origin xyz="0.038890872965260115 0.03889087296526011 0.082"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision name="A10_sphere1"><origin xyz="0.04596194077712559 0.045961940777125586 0.082"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8">
    <!-- flange -->
  </link>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <!-- Franka Hand -->
    <inertial>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/>
    </inertial>
    <collision name="A11_cylinder"><origin xyz="0 0 0.04" rpy="0 1.5707963267948966 1.5707963267948966"/><geometry><cylinder radius="0.076" length="0.1"/></geometry></collision>
    <collision name="A11_sphere0"><origin xyz="0 -0.05 0.04"/><geometry><sphere radius="0.076"/></geometry></collision>
    <collision name="A11_sphere1"><origin xyz="0 0.05 0.04"/><geometry><sphere radius="0.076"/></geometry></collision>
    <collision name="A12_cylinder"><origin xyz="0 0 0.1" rpy="0 1.5707963267948966 1.5707963267948966"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
    <collision name="A12_sphere0"><origin xyz="0 -0.05 0.1"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision name="A12_sphere1"><origin xyz="0 0.05 0.1"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_hand_tcp">
    <!-- tool centre point (TCP) -->
  </link>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="100"/>
  </joint>
  <link name="panda_leftfinger">
    <!-- covered by capsule A12 of the hand -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/>
    </inertial>
  </link>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="100"/>
  </joint>
  <link name="panda_rightfinger">
    <!-- covered by capsule A12 of the hand -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/>
    </inertial>
  </link>
</robot>
