//! Two made-up arms with no closed form, for the 1D-search classes of
//! `analytic_ik` (IK-Geo's `two_intersecting` and `two_parallel`): the
//! robots suite checks their solutions and the ik-geo benchmark times them
//! against ik-geo's searches on the same chains, so both name one
//! definition.

use screwgen::Kinematics;

/// The Panda with joints 3 and 5 moved 50 mm off the base axis (axes 1, 2,
/// 3 no longer meet) and joint 7 held: no closed form either way; axes 1
/// and 2 meet, axes 5 and 6 meet, so it is solved by the 1D search over θ4,
/// as ik-geo's `two_intersecting` does.
///
/// ```
/// use screwgen::{AnalyticIk, Chain};
/// use screwgen_robots::OffsetPanda;
///
/// let target = OffsetPanda.forward_kinematics(&[0.3, -0.4, 0.2, -1.9, 0.1, 1.6, 0.0]);
/// let solutions = OffsetPanda.analytic_ik(&target, &[0.0]);
/// assert!(solutions.exact_count() > 0);
/// ```
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "joint1"),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.333], name = "joint2"),
    revolute(omega = [0, 0, 1], q = [0.05, 0, 0], name = "joint3"),
    revolute(omega = [0, -1, 0], q = [0.1325, 0, 0.649], name = "joint4"),
    revolute(omega = [0, 0, 1], q = [0.05, 0, 0], name = "joint5"),
    revolute(omega = [0, -1, 0], q = [0.05, 0, 1.033], name = "joint6"),
    revolute(omega = [0, 0, -1], q = [0.138, 0, 0], name = "joint7"),
    g0(
        rotation = [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
        translation = [0.138, 0, 0.926],
    ),
    analytic_ik(free = ["joint7"]),
)]
pub struct OffsetPanda;

/// Axes 2 and 3 parallel, axes 5 and 6 meeting, nothing else (axes 1 and 2
/// miss by 50 mm): the 1D search after a parallel elbow (ik-geo's
/// `two_parallel` and `two_intersecting` both apply).
///
/// ```
/// use screwgen::{AnalyticIk, Chain};
/// use screwgen_robots::ParallelElbow;
///
/// let target = ParallelElbow.forward_kinematics(&[0.3, -0.4, 0.7, 0.2, -0.5, 0.4]);
/// let solutions = ParallelElbow.analytic_ik(&target, &[]);
/// assert!(solutions.exact_count() > 0);
/// ```
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 1, 0], q = [0.05, 0, 0.3]),
    revolute(omega = [0, 1, 0], q = [0.45, 0, 0.3]),
    revolute(omega = [1, 0, 0], q = [0, 0.05, 0.35]),
    revolute(omega = [0, 0, 1], q = [0.9, 0.1, 0]),
    revolute(omega = [0, 1, 0], q = [0.9, 0, 0.5]),
    g0(translation = [1.0, 0.1, 0.5]),
    analytic_ik,
)]
pub struct ParallelElbow;
