<?xml version="1.0"?>
<!--
  Robotiq 2F-85 adaptive gripper, the linkage as a tree with mimic joints:
  kinematics only (links, joints, origins, axes, limits, mimics; no meshes,
  inertials, visuals, collisions, materials or transmissions).

  Extracted from ravens/environments/assets/ur5/gripper/robotiq_2f_85.urdf of
  the repository google-research/ravens (https://github.com/google-research/ravens),
  commit f15778f57a7cc17236bfa2585db01c1fe84d9ff3, under the repository's
  Apache-2.0 license (its source files read "Copyright 2021 The Ravens
  Authors"); the model itself was generated from a Robotiq xacro. Joint and link
  names, the order of the elements, and every number are as published.

  One actuated joint, robotiq_2f_85_right_driver_joint; the five other moving
  joints mimic it with multiplier 1 or -1 (the four-bar linkages of both
  fingers kept open as a tree, as the URDF does).
-->
<robot name="robotiq_2f_85">
  <link name="base_link"/>
  <joint name="base_link_robotiq_2f_85_base_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="base_link"/>
    <child link="robotiq_2f_85_base"/>
  </joint>
  <link name="robotiq_2f_85_base"/>
  <joint name="robotiq_2f_85_right_driver_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0.0306011 0.054904"/>
    <parent link="robotiq_2f_85_base"/>
    <child link="robotiq_2f_85_right_driver"/>
    <axis xyz="1 0 0"/>
    <limit effort="60" lower="0.0" upper="0.834" velocity="1.91986177778"/>
  </joint>
  <link name="robotiq_2f_85_right_driver"/>
  <joint name="robotiq_2f_85_right_coupler_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0.0315 -0.0041"/>
    <parent link="robotiq_2f_85_right_driver"/>
    <child link="robotiq_2f_85_right_coupler"/>
  </joint>
  <link name="robotiq_2f_85_right_coupler"/>
  <joint name="robotiq_2f_85_right_follower_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0.0061 0.0471"/>
    <parent link="robotiq_2f_85_right_coupler"/>
    <child link="robotiq_2f_85_right_follower"/>
    <axis xyz="1 0 0"/>
    <limit effort="176" lower="-2.96705911111" upper="2.96705911111" velocity="1.91986177778"/>
    <mimic joint="robotiq_2f_85_right_driver_joint" multiplier="-1"/>
  </joint>
  <link name="robotiq_2f_85_right_follower"/>
  <joint name="robotiq_2f_85_right_pad_joint" type="fixed">
    <parent link="robotiq_2f_85_right_follower"/>
    <child link="robotiq_2f_85_right_pad"/>
  </joint>
  <link name="robotiq_2f_85_right_pad"/>
  <joint name="robotiq_2f_85_right_spring_link_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0.012 0.0614"/>
    <parent link="robotiq_2f_85_base"/>
    <child link="robotiq_2f_85_right_spring_link"/>
    <axis xyz="1 0 0"/>
    <limit effort="176" lower="-2.96705911111" upper="2.96705911111" velocity="1.91986177778"/>
    <mimic joint="robotiq_2f_85_right_driver_joint" multiplier="1"/>
  </joint>
  <link name="robotiq_2f_85_right_spring_link"/>
  <joint name="robotiq_2f_85_left_driver_joint" type="revolute">
    <origin rpy="0 0 3.141592653589793" xyz="0 -0.0306011 0.054904"/>
    <parent link="robotiq_2f_85_base"/>
    <child link="robotiq_2f_85_left_driver"/>
    <axis xyz="1 0 0"/>
    <limit effort="176" lower="0.0" upper="0.834" velocity="1.91986177778"/>
    <mimic joint="robotiq_2f_85_right_driver_joint" multiplier="1"/>
  </joint>
  <link name="robotiq_2f_85_left_driver"/>
  <joint name="robotiq_2f_85_left_coupler_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0.0315 -0.0041"/>
    <parent link="robotiq_2f_85_left_driver"/>
    <child link="robotiq_2f_85_left_coupler"/>
  </joint>
  <link name="robotiq_2f_85_left_coupler"/>
  <joint name="robotiq_2f_85_left_follower_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0.0061 0.0471"/>
    <parent link="robotiq_2f_85_left_coupler"/>
    <child link="robotiq_2f_85_left_follower"/>
    <axis xyz="1 0 0"/>
    <limit effort="176" lower="-2.96705911111" upper="2.96705911111" velocity="1.91986177778"/>
    <mimic joint="robotiq_2f_85_right_driver_joint" multiplier="-1"/>
  </joint>
  <link name="robotiq_2f_85_left_follower"/>
  <joint name="robotiq_2f_85_left_pad_joint" type="fixed">
    <parent link="robotiq_2f_85_left_follower"/>
    <child link="robotiq_2f_85_left_pad"/>
  </joint>
  <link name="robotiq_2f_85_left_pad"/>
  <joint name="robotiq_2f_85_left_spring_link_joint" type="revolute">
    <origin rpy="0 0 3.141592653589793" xyz="0 -0.012 0.0614"/>
    <parent link="robotiq_2f_85_base"/>
    <child link="robotiq_2f_85_left_spring_link"/>
    <axis xyz="1 0 0"/>
    <limit effort="176" lower="-2.96705911111" upper="2.96705911111" velocity="1.91986177778"/>
    <mimic joint="robotiq_2f_85_right_driver_joint" multiplier="1"/>
  </joint>
  <link name="robotiq_2f_85_left_spring_link"/>
</robot>
