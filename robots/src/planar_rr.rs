//! The planar two-link (RR) arm of the lecture notes' first example.
//!
//! Source: the planar RR example of the lecture notes "Manipulator
//! Jacobians" (cited in ARCHITECTURE.md; "Example" and "Example Revisited"),
//! which give
//! x = l1 cos θ1 + l2 cos(θ1 + θ2), y = l1 sin θ1 + l2 sin(θ1 + θ2) and
//! J^s = [[0, l1 s1], [0, -l1 c1], [0, 0], [0, 0], [0, 0], [1, 1]]
//! (the tip-velocity vector of "Example Revisited" is corrected by erratum 1).
//!
//! Frames: the base frame has its origin on the shoulder axis, z along both
//! joint axes, and x along the outstretched arm at θ = 0. The tool frame sits
//! at the tip, l1 + l2 along x, with the base frame's orientation.

use screwgen::Kinematics;

/// A planar arm with two parallel revolute joints (RR) and link lengths `l1`, `l2`.
///
/// Both joints turn about z: the shoulder through the origin, the elbow
/// through (l1, 0, 0) at θ = 0. The tool frame is at (l1 + l2, 0, 0) with the
/// base orientation, so the tip is at
/// (l1 c1 + l2 c12, l1 s1 + l2 s12, 0) and the tool is rotated by θ1 + θ2 about z.
///
/// Data: the lecture notes' first example (see the module source).
///
/// ```
/// use screwgen::Chain;
/// use screwgen_robots::PlanarRR;
///
/// let arm = PlanarRR { l1: 1.0, l2: 0.5 };
/// let pose = arm.forward_kinematics(&[core::f64::consts::FRAC_PI_2, 0.0]);
/// assert!(pose.translation.x.abs() < 1e-12);
/// assert!((pose.translation.y - 1.5).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "shoulder"),
    revolute(omega = [0, 0, 1], q = [l1, 0, 0], name = "elbow"),
    g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [l1 + l2, 0, 0]),
)]
pub struct PlanarRR {
    /// Length of the first link, shoulder axis to elbow axis (m).
    pub l1: f64,
    /// Length of the second link, elbow axis to tip (m).
    pub l2: f64,
}
