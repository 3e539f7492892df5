<?xml version="1.0"?>
<!--
  A calibrated UR10 (UR10e-like): the catalog's ur10.urdf with every joint origin
  moved by a made-up calibration of the size a real one carries (UR's robot-specific
  calibration, and the calibrated UR10e of EAIK's issue 25 whose axes 2, 3, 4 are a
  hair off parallel): about 1e-5 rad on the origins' rpy and 1e-6 m on their xyz.
  Not a real robot's numbers; written for the tests of
  `analytic_ik(angle_tolerance = .., distance_tolerance = ..)`:

    joint | origin xyz change (m)        | origin rpy change (rad)
    2     | (+0.8e-6, -1.1e-6, +0.6e-6)  | (+0.9e-5, +0.4e-5, -0.7e-5)
    3     | (+1.2e-6, +0.7e-6, -0.9e-6)  | (-0.6e-5, +1.3e-5, +0.5e-5)
    4     | (-0.5e-6, +1.0e-6, +1.1e-6)  | (+1.1e-5, -0.8e-5, +0.3e-5)
    5     | (+0.9e-6, -0.4e-6, +0.7e-6)  | (-0.5e-5, +0.6e-5, +1.0e-5)
    6     | (-1.0e-6, +0.8e-6, -0.6e-6)  | (+0.7e-5, -1.2e-5, -0.4e-5)

  So axes 2, 3, 4 are about 1e-5 rad off parallel and axes 5 and 6 about 1e-6 m
  off meeting; the UR10's ranges, efforts and velocities are kept.
-->
<robot name="ur10_calibrated">
  <link name="base_link"/>
  <link name="shoulder_link"/>
  <link name="upper_arm_link"/>
  <link name="forearm_link"/>
  <link name="wrist_1_link"/>
  <link name="wrist_2_link"/>
  <link name="wrist_3_link"/>
  <link name="tool0"/>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.16"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="8e-07 -1.1e-06 0.1273006" rpy="1.5708053267948965 4e-06 -7e-06"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.16"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.6119988 7e-07 -9e-07" rpy="-6e-06 1.3e-05 5e-06"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.5723005 1e-06 1.1e-06" rpy="1.1e-05 -8e-06 3e-06"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="56" velocity="3.2"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="9e-07 -4e-07 0.1639417" rpy="1.5707913267948965 6e-06 1e-05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="56" velocity="3.2"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="-1e-06 8e-07 0.1156994" rpy="-1.5707893267948965 -1.2e-05 -4e-06"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="56" velocity="3.2"/>
  </joint>
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0922" rpy="0 0 0"/>
  </joint>
</robot>
