//! Whole robots: kinematic trees generated from URDF files with
//! `frames = [..]`, every listed frame at once, sharing the common trunk.

use screwgen::Kinematics;

/// The Unitree G1 humanoid (29 joints): both hands, both feet and the head
/// in one pass, from `urdf/g1_29dof.urdf` (a kinematics-only extract of
/// Unitree's `g1_29dof.urdf`, `unitreerobotics/unitree_ros`, BSD-3-Clause).
///
/// θ is depth-first from the pelvis in the file's order: the left leg (6),
/// the right leg (6), the waist (3), the left arm (7), the right arm (7)
/// ([`G1::JOINT_NAMES`]). The head sits behind the waist's three joints; the
/// feet behind their leg's six.
///
/// ```
/// use screwgen::Tree;
/// use screwgen_robots::G1;
///
/// let [left_hand, _, left_foot, _, _] = G1.frame_poses(&[0.0; 29]);
/// // Standing straight: the feet 0.76 m below the pelvis, the hands level with it.
/// assert!((left_foot.translation.z + 0.7569).abs() < 1e-4);
/// assert!(left_hand.translation.z > 0.0);
/// assert_eq!(G1::FRAME_NAMES[4], "head_link");
/// // The head does not move with the legs: their columns are exactly zero.
/// let [.., head_jacobian] = G1.frame_spatial_jacobians(&[0.1; 29]);
/// assert_eq!(head_jacobian.column(0).amax(), 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Kinematics)]
#[chain(
    urdf = "urdf/g1_29dof.urdf",
    base = "pelvis",
    frames = [
        "left_rubber_hand",
        "right_rubber_hand",
        "left_ankle_roll_link",
        "right_ankle_roll_link",
        "head_link"
    ]
)]
pub struct G1;

/// The Franka Emika Panda with every link frame (`panda_link1` to
/// `panda_link8`, from `urdf/panda.urdf`): for collision checking with
/// spheres on every link. Frame k is link k + 1; the last, `panda_link8`, is
/// the flange frame of [`Panda`](crate::Panda).
///
/// ```
/// use screwgen::{Chain, Tree};
/// use screwgen_robots::{Panda, PandaLinks};
///
/// let theta = [0.1, -0.4, 0.3, -1.9, 0.2, 1.4, -0.5];
/// let links = PandaLinks.frame_poses(&theta);
/// let flange = Panda.forward_kinematics(&theta);
/// assert!((links[7].to_homogeneous() - flange.to_homogeneous()).amax() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Kinematics)]
#[chain(
    urdf = "urdf/panda.urdf",
    base = "panda_link0",
    frames = [
        "panda_link1",
        "panda_link2",
        "panda_link3",
        "panda_link4",
        "panda_link5",
        "panda_link6",
        "panda_link7",
        "panda_link8"
    ]
)]
pub struct PandaLinks;

/// The Robotiq 2F-85 gripper: one actuated joint and five mimic joints
/// (the linkages of both fingers), both pads and both spring links, from
/// `urdf/robotiq_2f_85.urdf` (a kinematics-only extract of
/// `google-research/ravens`, Apache-2.0).
///
/// ```
/// use screwgen::Tree;
/// use screwgen_robots::Robotiq2f85;
///
/// assert_eq!(Robotiq2f85::DOF, 1);
/// let [open, ..] = Robotiq2f85.frame_poses(&[0.0]);
/// let [closed, ..] = Robotiq2f85.frame_poses(&[0.8]);
/// // Closing moves the right pad towards the middle, keeping it parallel.
/// assert!(closed.translation.y < open.translation.y);
/// assert!((closed.rotation - open.rotation).amax() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Kinematics)]
#[chain(
    urdf = "urdf/robotiq_2f_85.urdf",
    base = "base_link",
    frames = [
        "robotiq_2f_85_right_pad",
        "robotiq_2f_85_left_pad",
        "robotiq_2f_85_right_spring_link",
        "robotiq_2f_85_left_spring_link"
    ]
)]
pub struct Robotiq2f85;

/// Baxter (Rethink Robotics), a dual-arm robot: both grippers and the head
/// on one torso, 15 joints (`head_pan`, then the right arm's seven, then the
/// left arm's, in file order), from `urdf/baxter.urdf` (a kinematics-only
/// extract of `RethinkRobotics/baxter_common`, BSD). The arms share no
/// joint, so each gripper's Jacobian is zero in the other arm's columns and
/// in the head's: the two hands can be driven as one stacked system (see
/// [`screwgen::Tree`]).
///
/// ```
/// use screwgen::Tree;
/// use screwgen_robots::Baxter;
///
/// assert_eq!(Baxter::DOF, 15);
/// assert_eq!(Baxter::JOINT_NAMES[0], "head_pan");
/// let [right, left, _head] = Baxter.frame_spatial_jacobians(&[0.2; 15]);
/// // Column 1 is right_s0, column 8 left_s0.
/// assert!(right.column(1).amax() > 0.0 && right.column(8).amax() == 0.0);
/// assert!(left.column(8).amax() > 0.0 && left.column(1).amax() == 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Kinematics)]
#[chain(
    urdf = "urdf/baxter.urdf",
    base = "base",
    frames = ["right_gripper", "left_gripper", "head"]
)]
pub struct Baxter;
