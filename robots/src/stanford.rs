//! The Stanford-type RRPRRR arm of the lecture notes' second example.
//!
//! Source: the Stanford arm example of the lecture notes "Manipulator
//! Jacobians" (cited in ARCHITECTURE.md), with the errata's correction: the
//! twists and g0 are taken at θ = 0, so the wrist point is (0, l1, l0) (not
//! l1 + θ3), and ξ_2 = [0, -l0, 0, -1, 0, 0].
//! The zero-configuration twists [v; ω] are
//!
//! | joint | kind | ω | q (point on the axis) | ξ |
//! |---|---|---|---|---|
//! | 1 | revolute | (0, 0, 1) | (0, 0, l0) | [0, 0, 0, 0, 0, 1] |
//! | 2 | revolute | (-1, 0, 0) | (0, 0, l0) | [0, -l0, 0, -1, 0, 0] |
//! | 3 | prismatic | v = (0, 1, 0) | | [0, 1, 0, 0, 0, 0] |
//! | 4 | revolute | (0, 0, 1) | (0, l1, l0) | [l1, 0, 0, 0, 0, 1] |
//! | 5 | revolute | (-1, 0, 0) | (0, l1, l0) | [0, -l0, l1, -1, 0, 0] |
//! | 6 | revolute | (0, 1, 0) | (0, l1, l0) | [-l0, 0, 0, 0, 1, 0] |
//!
//! and g0 = (I, (0, l1, l0)).
//!
//! Frames: the base frame has its origin on the floor below the shoulder,
//! z up along the first joint axis; at θ = 0 the boom points along +y. The
//! tool frame is at the wrist centre (where the last three axes meet) with
//! the base frame's orientation.

use screwgen::Kinematics;

/// A Stanford-type arm: two revolute joints, a prismatic boom and a
/// spherical wrist (RRPRRR), with shoulder height `l0` and boom length `l1`.
///
/// At θ = 0 the boom points along +y from the shoulder (0, 0, l0); the boom
/// joint θ3 extends it along its own direction, and the wrist centre is at
/// (0, l1 + θ3, l0) before the first two joints turn it. The tool frame is
/// at the wrist centre with the base orientation at θ = 0.
///
/// Data: the lecture notes' second example with the errata (see the module source).
///
/// ```
/// use screwgen::Chain;
/// use screwgen_robots::StanfordArm;
///
/// let arm = StanfordArm { l0: 1.0, l1: 0.5 };
/// let pose = arm.forward_kinematics(&[0.0, 0.0, 0.25, 0.0, 0.0, 0.0]);
/// assert!((pose.translation.y - 0.75).abs() < 1e-12);
/// assert!((pose.translation.z - 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, l0], name = "waist"),
    revolute(omega = [-1, 0, 0], q = [0, 0, l0], name = "shoulder"),
    prismatic(v = [0, 1, 0], name = "boom"),
    revolute(omega = [0, 0, 1], q = [0, l1, l0], name = "wrist_roll"),
    revolute(omega = [-1, 0, 0], q = [0, l1, l0], name = "wrist_pitch"),
    revolute(omega = [0, 1, 0], q = [0, l1, l0], name = "wrist_yaw"),
    g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0, l1, l0]),
    analytic_ik,
)]
pub struct StanfordArm {
    /// Height of the shoulder (the first two axes' intersection) above the base (m).
    pub l0: f64,
    /// Boom length from the shoulder to the wrist centre at θ3 = 0 (m).
    pub l1: f64,
}
