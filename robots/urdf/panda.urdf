<?xml version="1.0"?>
<!--
  Franka Emika Panda: the kinematic chain from the base to the flange.

  Written from Franka Emika, "Franka Control Interface (FCI) documentation", section
  "Robot and interface specifications / Control parameters" (modified DH incl. the
  flange, and the joint-space limits), the same numbers as robots/src/panda.rs:

    joint  | a (m)   | d (m) | alpha (rad) | q_min   | q_max
    1      | 0       | 0.333 |  0          | -2.8973 | 2.8973
    2      | 0       | 0     | -pi/2       | -1.7628 | 1.7628
    3      | 0       | 0.316 |  pi/2       | -2.8973 | 2.8973
    4      | 0.0825  | 0     |  pi/2       | -3.0718 | -0.0698
    5      | -0.0825 | 0.384 | -pi/2       | -2.8973 | 2.8973
    6      | 0       | 0     |  pi/2       | -0.0175 | 3.7525
    7      | 0.088   | 0     |  pi/2       | -2.8973 | 2.8973
    flange | 0       | 0.107 |  0          |         |

  Effort (N m) and velocity (rad/s) are the same page's torque and velocity limits;
  they are required by the URDF format and not used for kinematics.

  Frames: panda_link0 is Franka's base frame O (z up along joint 1), panda_link8 the
  flange F. With the modified (Craig) convention, T_{i-1,i} = Rot_x(alpha_{i-1})
  Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i), so joint i's <origin> is
  xyz="a_{i-1}  -d_i sin(alpha_{i-1})  d_i cos(alpha_{i-1})" rpy="alpha_{i-1} 0 0",
  about the joint's z axis (as in Franka's own description). pi/2 is written as
  1.5707963267948966, the double nearest to it (what xacro's ${pi/2} writes); its
  cosine, 6.1e-17, snaps to 0.

  panda_hand is the Franka Hand's frame on the flange, turned by -pi/4 about the flange's
  z axis, as in Franka's franka_description (hand.xacro: the hand joint's origin
  rpy="0 0 ${-pi/4}"); no gripper joints.
-->
<robot name="panda">
  <link name="panda_link0"/>
  <link name="panda_link1"/>
  <link name="panda_link2"/>
  <link name="panda_link3"/>
  <link name="panda_link4"/>
  <link name="panda_link5"/>
  <link name="panda_link6"/>
  <link name="panda_link7"/>
  <link name="panda_link8"/>
  <link name="panda_hand"/>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.570796326794896648966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.570796326794896648966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.570796326794896648966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.570796326794896648966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
</robot>
