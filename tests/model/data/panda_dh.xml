<!-- An independent model of the bundled Panda for tests/model/bundled_arms_test.cpp, written by
     hand from Franka's modified-DH table (body pos = (a_{i-1}, -sin(alpha_{i-1}) d_i,
     cos(alpha_{i-1}) d_i), quat = RotX(alpha_{i-1})), Gaz et al. 2019 inertials in MuJoCo's
     fullinertia order (Ixx Iyy Izz Ixy Ixz Iyz), c1z = 0 (it does not enter the joint torques),
     and the Franka Hand of franka_ros inertial.yaml; fingers welded closed (no joints). -->
<mujoco model="panda_dh">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" gravity="0 0 -9.81">
    <flag contact="disable" constraint="disable" passive="disable"/>
  </option>
  <default><joint axis="0 0 1" damping="0" armature="0" frictionloss="0"/></default>
  <worldbody>
    <body name="link1" pos="0 0 0.333">
      <joint name="j1"/>
      <inertial pos="0.003875 0.002081 0" mass="4.970684" fullinertia="0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169"/>
      <body name="link2" quat="1 -1 0 0">
        <joint name="j2"/>
        <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926" fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704"/>
        <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
          <joint name="j3"/>
          <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604" fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
          <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
            <joint name="j4"/>
            <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895" fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
            <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
              <joint name="j5"/>
              <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946" fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229"/>
              <body name="link6" quat="1 1 0 0">
                <joint name="j6"/>
                <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555" fullinertia="0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341"/>
                <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                  <joint name="j7"/>
                  <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522" fullinertia="0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741"/>
                  <site name="flange" pos="0 0 0.107"/>
                  <body name="hand" pos="0 0 0.107" quat="0.9238795325112867 0 0 -0.3826834323650898">
                    <inertial pos="-0.01 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                    <site name="tcp" pos="0 0 0.1034"/>
                    <body name="left_finger" pos="0 0 0.0584">
                      <inertial pos="0 0 0" mass="0.015" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                    </body>
                    <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                      <inertial pos="0 0 0" mass="0.015" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
