<!-- An independent model of the bundled UR5e for tests/model/bundled_arms_test.cpp, written by
     hand from UR's standard DH table: body i = DH frame i (distal), placed in frame i-1 at
     theta_i = 0 by TransZ(d_i) TransX(a_i) RotX(alpha_i); joint i turns about z_{i-1}, i.e. in
     body i about axis (0, sin alpha_i, cos alpha_i) through (-a_i, -d_i sin alpha_i,
     -d_i cos alpha_i). Masses and CoMs in DH frame i as UR publishes them; the cylinder inertias
     of the ROS 2 description scaled to UR's masses, turned into DH-frame axes. The world frame is
     UR's Base frame; site "flange" = DH frame 6. -->
<mujoco model="ur5e_dh">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" gravity="0 0 -9.81">
    <flag contact="disable" constraint="disable" passive="disable"/>
  </option>
  <default><joint damping="0" armature="0" frictionloss="0"/></default>
  <worldbody>
    <body name="dh1" pos="0 0 0.1625" quat="1 1 0 0">
      <joint name="j1" pos="0 -0.1625 0" axis="0 1 0"/>
      <inertial pos="0 -0.02561 0.00193" mass="3.761" diaginertia="0.010436775 0.0067698 0.010436775"/>
      <body name="dh2" pos="-0.425 0 0">
        <joint name="j2" pos="0.425 0 0" axis="0 0 1"/>
        <inertial pos="0.2125 0 0.11336" mass="8.058" quat="1 0 1 0" diaginertia="0.1285418875 0.1285418875 0.0145044"/>
        <body name="dh3" pos="-0.3922 0 0">
          <joint name="j3" pos="0.3922 0 0" axis="0 0 1"/>
          <inertial pos="0.15 0 0.0265" mass="2.846" quat="1 0 1 0" diaginertia="0.0390425758866625 0.0390425758866625 0.0051228"/>
          <body name="dh4" pos="0 0 0.1333" quat="1 1 0 0">
            <joint name="j4" pos="0 -0.1333 0" axis="0 1 0"/>
            <inertial pos="0 -0.0018 0.01634" mass="1.37" diaginertia="0.002877 0.002466 0.002877"/>
            <body name="dh5" pos="0 0 0.0997" quat="1 -1 0 0">
              <joint name="j5" pos="0 0.0997 0" axis="0 -1 0"/>
              <inertial pos="0 0.0018 0.01634" mass="1.3" diaginertia="0.00273 0.00234 0.00273"/>
              <body name="dh6" pos="0 0 0.0996">
                <joint name="j6" pos="0 0 -0.0996" axis="0 0 1"/>
                <inertial pos="0 0 -0.001159" mass="0.365" diaginertia="0.00019212352916666 0.00019212352916666 0.000256640625"/>
                <site name="flange" pos="0 0 0"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
