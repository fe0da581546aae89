<robot name="two"><link name="base"/>
<link name="a"><inertial><origin xyz="0.1 0 0" rpy="0.1 0.2 0.3"/><mass value="1"/><inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
<link name="b"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
<link name="tip"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
<joint name="j2" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0.3 0 0" rpy="0 1.57 0"/><axis xyz="0 1 0"/><limit lower="-0.2" upper="0.2" effort="5" velocity="3"/><dynamics damping="0.1" friction="0.2"/></joint>
<joint name="t" type="fixed"><parent link="b"/><child link="tip"/><origin xyz="0.1 0 0"/></joint>
</robot>
