//! Universal Robots UR10 (CB3 series), a 6R collaborative arm.
//!
//! Source: Universal Robots, "DH Parameters for calculations of kinematics and
//! dynamics", <https://www.universal-robots.com/articles/ur/application-installation/dh-parameters-for-calculations-of-kinematics-and-dynamics/>,
//! table "UR10" (standard DH; UR's `a` is Wikipedia's `r`):
//!
//! | joint | θ offset | a (m) | d (m) | α (rad) |
//! |---|---|---|---|---|
//! | 1 | 0 | 0 | 0.1273 | π/2 |
//! | 2 | 0 | -0.612 | 0 | 0 |
//! | 3 | 0 | -0.5723 | 0 | 0 |
//! | 4 | 0 | 0 | 0.163941 | π/2 |
//! | 5 | 0 | 0 | 0.1157 | -π/2 |
//! | 6 | 0 | 0 | 0.0922 | 0 |
//!
//! Joint ranges: ±360° for every joint (UR10 User Manual, CB3, version 3.13,
//! technical specifications). Joint names follow UR's base, shoulder, elbow,
//! wrist 1-3 (as in UR's ROS description: `shoulder_pan_joint` ...).
//!
//! Frames: the base frame is the DH frame 0 (origin on the base axis at the
//! mounting flange, z up along joint 1); the tool frame is the DH frame 6, the
//! tool flange (UR's `tool0`). At θ = 0 the arm lies stretched along -x.
//! The PoE description below was computed from the table at θ = 0: joint i
//! turns about z_{i-1} through the origin of frame i-1, and g0 = T_06(0).

use screwgen::Kinematics;

/// The Universal Robots UR10 (CB3), base frame = DH base frame, tool frame = tool flange.
///
/// At θ = 0: joint 1 turns about +z through the base origin; joints 2, 3, 4
/// about -y at heights d1 = 0.1273 m and x = 0, -0.612, -1.1843 m; joint 5
/// about -z through y = -0.163941 m; joint 6 about -y at z = d1 - d5. The
/// flange is at (-1.1843, -0.256141, 0.0116) m with its z axis along -y.
///
/// Data: Universal Robots' published DH parameters (see the module source).
///
/// ```
/// use screwgen::Chain;
/// use screwgen_robots::Ur10;
///
/// let jacobian = Ur10.spatial_jacobian(&[0.1, -0.2, 0.3, -0.4, 0.5, -0.6]);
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
        q = [0, 0, 0.1273],
        name = "shoulder_lift",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [-0.612, 0, 0.1273],
        name = "elbow",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [-0.612 - 0.5723, 0, 0.1273],
        name = "wrist_1",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, 0, -1],
        q = [-0.612 - 0.5723, -0.163941, 0],
        name = "wrist_2",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [-0.612 - 0.5723, 0, 0.1273 - 0.1157],
        name = "wrist_3",
        limits = [-6.283185307179586, 6.283185307179586],
    ),
    g0(
        rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
        translation = [-0.612 - 0.5723, -0.163941 - 0.0922, 0.1273 - 0.1157],
    ),
    analytic_ik,
)]
pub struct Ur10;
