<?xml version="1.0"?>
<!-- The thesis elbow arm (thesis A.1; docs/arms.md `elbow3`) as a URDF for the whole-arm path
 (arms from files: whole-arm repulsion, trap escape; docs/trap-escape.md). Kinematics, masses,
 inertias and joint limits are the built-in elbow3's (tests/model/elbow3_urdf_test.cpp checks that
 its chain dynamics equal the closed-form model); no torque limits (effort 0), as the thesis arm.
 Collision shapes (an assumption: the thesis gives none): capsules (URDF: a cylinder with a
 sphere of its radius on each end) round the base column (r 4 cm, from the floor to the shoulder),
 the upper arm (r 3 cm, shoulder to elbow) and the forearm (r 2 cm, ending at the tool point).
-->
<robot name="elbow3">
  <link name="base"/>
  <link name="link1">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.050000000000000003" iyy="0.050000000000000003" izz="0.10000000000000001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision name="column_cylinder"><origin xyz="0 0 -0.095000000000000001" rpy="0 0 0"/><geometry><cylinder radius="0.040000000000000001" length="0.10999999999999999"/></geometry></collision>
    <collision name="column_sphere0"><origin xyz="0 0 -0.14999999999999999"/><geometry><sphere radius="0.040000000000000001"/></geometry></collision>
    <collision name="column_sphere1"><origin xyz="0 0 -0.040000000000000001"/><geometry><sphere radius="0.040000000000000001"/></geometry></collision>
  </link>
  <link name="link2">
    <inertial><origin xyz="0.14999999999999999 0 0"/><mass value="2"/><inertia ixx="0.001" iyy="0.10000000000000001" izz="0.10000000000000001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision name="upper_arm_cylinder"><origin xyz="0.16499999999999998 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.029999999999999999" length="0.27000000000000002"/></geometry></collision>
    <collision name="upper_arm_sphere0"><origin xyz="0.029999999999999999 0 0"/><geometry><sphere radius="0.029999999999999999"/></geometry></collision>
    <collision name="upper_arm_sphere1"><origin xyz="0.29999999999999999 0 0"/><geometry><sphere radius="0.029999999999999999"/></geometry></collision>
  </link>
  <link name="link3">
    <inertial><origin xyz="0.14999999999999999 0 0"/><mass value="2"/><inertia ixx="0.001" iyy="0.10000000000000001" izz="0.10000000000000001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision name="forearm_cylinder"><origin xyz="0.15750000000000003 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.24500000000000002"/></geometry></collision>
    <collision name="forearm_sphere0"><origin xyz="0.035000000000000003 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
    <collision name="forearm_sphere1"><origin xyz="0.28000000000000003 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <link name="tool"/>
  <joint name="q1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0 0 0.19" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1.9199999999999999" upper="1.9199999999999999" effort="0" velocity="10"/></joint>
  <joint name="q2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-0.46999999999999997" upper="1.484" effort="0" velocity="10"/></joint>
  <joint name="q3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.29999999999999999 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.1299999999999999" upper="0" effort="0" velocity="10"/></joint>
  <joint name="tool_fixed" type="fixed"><parent link="link3"/><child link="tool"/><origin xyz="0.29999999999999999 0 0"/></joint>
</robot>
