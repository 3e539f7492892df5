<?xml version="1.0"?>
<!--
  Baxter Research Robot (Rethink Robotics): a dual-arm robot, two 7-joint arms
  and a panning head on one torso. Kinematics only: the links and the joints
  between base, head and both grippers, with their origins, axes and limits;
  no meshes, inertials, visuals, collisions, dynamics, transmissions, Gazebo
  tags, or the fixed sensor and collision frames off those paths.

  Extracted from baxter_description/urdf/baxter.urdf of the repository
  RethinkRobotics/baxter_common (https://github.com/RethinkRobotics/baxter_common),
  commit 009fa6a3ce4c3f2367a66400d1e6ebbce679776c, BSD license (its
  package.xml), Copyright Rethink Robotics Inc. Joint and link names, the
  order of the joints, and every number are as published.
-->
<robot name="baxter">
  <link name="base"/>
  <link name="torso"/>
  <link name="head"/>
  <link name="right_arm_mount"/>
  <link name="right_upper_shoulder"/>
  <link name="right_lower_shoulder"/>
  <link name="right_upper_elbow"/>
  <link name="right_lower_elbow"/>
  <link name="right_upper_forearm"/>
  <link name="right_lower_forearm"/>
  <link name="right_wrist"/>
  <link name="right_hand"/>
  <link name="right_gripper"/>
  <link name="left_arm_mount"/>
  <link name="left_upper_shoulder"/>
  <link name="left_lower_shoulder"/>
  <link name="left_upper_elbow"/>
  <link name="left_lower_elbow"/>
  <link name="left_upper_forearm"/>
  <link name="left_lower_forearm"/>
  <link name="left_wrist"/>
  <link name="left_hand"/>
  <link name="left_gripper"/>

  <joint name="torso_t0" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="base"/>
    <child link="torso"/>
  </joint>
  <joint name="head_pan" type="revolute">
    <origin rpy="0 0 0" xyz="0.0947 0 0.686"/>
    <axis xyz="0 0 1"/>
    <parent link="torso"/>
    <child link="head"/>
    <limit effort="50000" lower="-1.57079632679" upper="1.57079632679" velocity="10000"/>
  </joint>
  <joint name="right_torso_arm_mount" type="fixed">
    <origin rpy="0 0 -0.7854" xyz="0.024645 -0.219645 0.118588"/>
    <parent link="torso"/>
    <child link="right_arm_mount"/>
  </joint>
  <joint name="right_s0" type="revolute">
    <origin rpy="0 0 0" xyz="0.055695 0 0.011038"/>
    <axis xyz="0 0 1"/>
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <limit effort="60.0" lower="-1.70167993878" upper="1.70167993878" velocity="2.5"/>
  </joint>
  <joint name="right_s1" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.069 0 0.27035"/>
    <axis xyz="0 0 1"/>
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <limit effort="60.0" lower="-2.147" upper="1.047" velocity="2.5"/>
  </joint>
  <joint name="right_e0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.102 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <limit effort="60.0" lower="-3.05417993878" upper="3.05417993878" velocity="2.5"/>
  </joint>
  <joint name="right_e1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.069 0 0.26242"/>
    <axis xyz="0 0 1"/>
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <limit effort="60.0" lower="-0.05" upper="2.618" velocity="2.5"/>
  </joint>
  <joint name="right_w0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.10359 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <limit effort="20.0" lower="-3.059" upper="3.059" velocity="5.0"/>
  </joint>
  <joint name="right_w1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.01 0 0.2707"/>
    <axis xyz="0 0 1"/>
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <limit effort="20.0" lower="-1.57079632679" upper="2.094" velocity="5.0"/>
  </joint>
  <joint name="right_w2" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.115975 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <limit effort="20.0" lower="-3.059" upper="3.059" velocity="5.0"/>
  </joint>
  <joint name="right_hand" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.11355"/>
    <parent link="right_wrist"/>
    <child link="right_hand"/>
  </joint>
  <joint name="right_endpoint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0 0.05"/>
    <parent link="right_hand"/>
    <child link="right_gripper"/>
  </joint>
  <joint name="left_torso_arm_mount" type="fixed">
    <origin rpy="0 0 0.7854" xyz="0.024645 0.219645 0.118588"/>
    <parent link="torso"/>
    <child link="left_arm_mount"/>
  </joint>
  <joint name="left_s0" type="revolute">
    <origin rpy="0 0 0" xyz="0.055695 0 0.011038"/>
    <axis xyz="0 0 1"/>
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <limit effort="60.0" lower="-1.70167993878" upper="1.70167993878" velocity="2.5"/>
  </joint>
  <joint name="left_s1" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.069 0 0.27035"/>
    <axis xyz="0 0 1"/>
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <limit effort="60.0" lower="-2.147" upper="1.047" velocity="2.5"/>
  </joint>
  <joint name="left_e0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.102 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <limit effort="60.0" lower="-3.05417993878" upper="3.05417993878" velocity="2.5"/>
  </joint>
  <joint name="left_e1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.069 0 0.26242"/>
    <axis xyz="0 0 1"/>
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <limit effort="60.0" lower="-0.05" upper="2.618" velocity="2.5"/>
  </joint>
  <joint name="left_w0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.10359 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <limit effort="20.0" lower="-3.059" upper="3.059" velocity="5.0"/>
  </joint>
  <joint name="left_w1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.01 0 0.2707"/>
    <axis xyz="0 0 1"/>
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <limit effort="20.0" lower="-1.57079632679" upper="2.094" velocity="5.0"/>
  </joint>
  <joint name="left_w2" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.115975 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <limit effort="20.0" lower="-3.059" upper="3.059" velocity="5.0"/>
  </joint>
  <joint name="left_hand" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.11355"/>
    <parent link="left_wrist"/>
    <child link="left_hand"/>
  </joint>
  <joint name="left_endpoint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0 0.05"/>
    <parent link="left_hand"/>
    <child link="left_gripper"/>
  </joint>
</robot>
