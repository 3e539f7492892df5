//! Franka Emika Panda, a 7R torque-controlled arm.
//!
//! Source: Franka Emika, "Franka Control Interface (FCI) documentation",
//! section "Robot and interface specifications / Control parameters",
//! <https://frankaemika.github.io/docs/control_parameters.html> (the table in
//! `frankaemika/docs`, `source/dh-parameters.csv`). It uses the modified
//! (Craig) DH convention, T_{i-1,i} = Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i):
//!
//! | joint | a (m) | d (m) | α (rad) | θ |
//! |---|---|---|---|---|
//! | 1 | 0 | 0.333 | 0 | θ1 |
//! | 2 | 0 | 0 | -π/2 | θ2 |
//! | 3 | 0 | 0.316 | π/2 | θ3 |
//! | 4 | 0.0825 | 0 | π/2 | θ4 |
//! | 5 | -0.0825 | 0.384 | -π/2 | θ5 |
//! | 6 | 0 | 0 | π/2 | θ6 |
//! | 7 | 0.088 | 0 | π/2 | θ7 |
//! | flange | 0 | 0.107 | 0 | 0 |
//!
//! Joint limits: q_min / q_max of the same page (Panda joint-space limits);
//! velocity limits its q̇_max (2.175 rad/s for joints 1-4, 2.61 rad/s for
//! 5-7) and effort limits its τ_j,max (87 N·m for joints 1-4, 12 N·m for 5-7).
//!
//! Frames: the base frame is the DH frame 0 (Franka's `O`, the robot base,
//! z up along joint 1); the tool frame is the flange frame `F` (DH row
//! "flange"), not the hand or TCP. At θ = 0 the arm stands straight up with
//! the flange at (0.088, 0, 0.926) m and its z axis pointing down. The PoE
//! description below was computed from the table at θ = 0: joint i turns
//! about z_i through the origin of frame i, and g0 = T_0F(0). Note that
//! θ = 0 is outside the limits of joint 4 (q_max = -0.0698 rad); it is still
//! the reference configuration of the description.

use screwgen::Kinematics;

/// The Franka Emika Panda, base frame = Franka's base frame `O`, tool frame = flange `F`.
///
/// At θ = 0: joints 1, 3, 5 turn about +z through the base axis; joint 2
/// about +y at z = 0.333 m; joint 4 about -y through (0.0825, 0, 0.649) m;
/// joint 6 about -y at z = 1.033 m; joint 7 about -z through x = 0.088 m.
/// The flange is at (0.088, 0, 0.926) m, rotated by π about x.
///
/// Data: Franka Emika's published modified-DH table incl. the flange (see
/// the module source).
///
/// ```
/// use screwgen::Chain;
/// use screwgen_robots::Panda;
///
/// let pose = Panda.forward_kinematics(&[0.0; 7]);
/// assert!((pose.translation.z - 0.926).abs() < 1e-12);
/// assert_eq!(Panda::JOINT_NAMES[6], "joint7");
/// assert_eq!(Panda.joint_velocity_limits()[4], Some(2.61));
/// assert_eq!(Panda.joint_effort_limits()[0], Some(87.0));
/// ```
///
/// Closed-form inverse kinematics with joint 7 held (`analytic_ik(free =
/// ["joint7"])`): axes 1, 2, 3 meet at the shoulder and axes 5 and 6 meet,
/// so read from the tool the arm is a spherical wrist after two
/// intersecting axes, up to 8 solutions for each value of θ7:
///
/// ```
/// use screwgen::{AnalyticIk, Chain};
/// use screwgen_robots::Panda;
///
/// let theta = [0.3, -0.6, 0.2, -1.7, -0.4, 1.9, 0.5];
/// let solutions = Panda.analytic_ik(&Panda.forward_kinematics(&theta), &[theta[6]]);
/// assert!(solutions.iter().any(|s| s.iter().zip(&theta).all(|(a, b)| (a - b).abs() < 1e-9)));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Kinematics)]
#[chain(
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "joint1",
        limits = [-2.8973, 2.8973],
        velocity_limit = 2.175,
        effort_limit = 87,
    ),
    revolute(
        omega = [0, 1, 0],
        q = [0, 0, 0.333],
        name = "joint2",
        limits = [-1.7628, 1.7628],
        velocity_limit = 2.175,
        effort_limit = 87,
    ),
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "joint3",
        limits = [-2.8973, 2.8973],
        velocity_limit = 2.175,
        effort_limit = 87,
    ),
    revolute(
        omega = [0, -1, 0],
        q = [0.0825, 0, 0.333 + 0.316],
        name = "joint4",
        limits = [-3.0718, -0.0698],
        velocity_limit = 2.175,
        effort_limit = 87,
    ),
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "joint5",
        limits = [-2.8973, 2.8973],
        velocity_limit = 2.61,
        effort_limit = 12,
    ),
    revolute(
        omega = [0, -1, 0],
        q = [0, 0, 0.333 + 0.316 + 0.384],
        name = "joint6",
        limits = [-0.0175, 3.7525],
        velocity_limit = 2.61,
        effort_limit = 12,
    ),
    revolute(
        omega = [0, 0, -1],
        q = [0.088, 0, 0],
        name = "joint7",
        limits = [-2.8973, 2.8973],
        velocity_limit = 2.61,
        effort_limit = 12,
    ),
    g0(
        rotation = [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
        translation = [0.088, 0, 0.333 + 0.316 + 0.384 - 0.107],
    ),
    analytic_ik(free = ["joint7"]),
)]
pub struct Panda;
