//! Universal Robots UR5 (CB3 series), a 6R collaborative arm.
//!
//! Source: Universal Robots, "DH Parameters for calculations of kinematics and
//! dynamics", <https://www.universal-robots.com/articles/ur/application-installation/dh-parameters-for-calculations-of-kinematics-and-dynamics/>,
//! table "UR5" (standard DH; UR's `a` is Wikipedia's `r`):
//!
//! | joint | θ offset | a (m) | d (m) | α (rad) |
//! |---|---|---|---|---|
//! | 1 | 0 | 0 | 0.089159 | π/2 |
//! | 2 | 0 | -0.425 | 0 | 0 |
//! | 3 | 0 | -0.39225 | 0 | 0 |
//! | 4 | 0 | 0 | 0.10915 | π/2 |
//! | 5 | 0 | 0 | 0.09465 | -π/2 |
//! | 6 | 0 | 0 | 0.0823 | 0 |
//!
//! Joint ranges: ±360° for every joint (UR5 User Manual, CB3, version 3.13,
//! technical specifications). Joint names follow UR's base, shoulder, elbow,
//! wrist 1-3 (as in UR's ROS description: `shoulder_pan_joint` ...).
//!
//! Frames: the base frame is the DH frame 0 (origin on the base axis at the
//! mounting flange, z up along joint 1); the tool frame is the DH frame 6, the
//! tool flange (UR's `tool0`). At θ = 0 the arm lies stretched along -x.
//! The PoE description below was computed from the table at θ = 0: joint i
//! turns about z_{i-1} through the origin of frame i-1, and g0 = T_06(0).

use screwgen::Kinematics;

/// The Universal Robots UR5 (CB3), base frame = DH base frame, tool frame = tool flange.
///
/// At θ = 0: joint 1 turns about +z through the base origin; joints 2, 3, 4
/// about -y at heights d1 = 0.089159 m and x = 0, -0.425, -0.81725 m; joint 5
/// about -z through y = -0.10915 m; joint 6 about -y at z = d1 - d5. The
/// flange is at (-0.81725, -0.19145, -0.005491) m with its z axis along -y.
///
/// Data: Universal Robots' published DH parameters (see the module source).
///
/// ```
/// use screwgen::Chain;
/// use screwgen_robots::Ur5;
///
/// let jacobian = Ur5.spatial_jacobian(&[0.1, -0.2, 0.3, -0.4, 0.5, -0.6]);
/// // The first column is the base joint's twist: pure rotation about z.
/// assert!((jacobian[(5, 0)] - 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Kinematics)]
#[chain(
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "shoulder_pan",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [0, 0, 0.089159],
        name = "shoulder_lift",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [-0.425, 0, 0.089159],
        name = "elbow",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [-0.425 - 0.39225, 0, 0.089159],
        name = "wrist_1",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, 0, -1],
        q = [-0.425 - 0.39225, -0.10915, 0],
        name = "wrist_2",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [-0.425 - 0.39225, 0, 0.089159 - 0.09465],
        name = "wrist_3",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    g0(
        rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
        translation = [-0.425 - 0.39225, -0.10915 - 0.0823, 0.089159 - 0.09465],
    ),
    analytic_ik,
)]
pub struct Ur5;
