//! A class read from the tool: a chain whose closed form is that of its
//! inverse (the Franka Emika Panda with joint 7 held: axes 1, 2, 3 meet at
//! the shoulder, axes 5 and 6 meet, so read from the tool it is a
//! spherical wrist after two intersecting axes).
//!
//! With g0 the home pose and ζ_i = Ad_{g0⁻¹} ξ_i the twists in the tool
//! frame at θ = 0, g_e(θ) = exp(ξ_1 θ_1) ⋯ exp(ξ_6 θ_6) g0
//! = g0 exp(ζ_1 θ_1) ⋯ exp(ζ_6 θ_6), so
//!
//! g_e(θ)⁻¹ = exp(−ζ_6 θ_6) ⋯ exp(−ζ_1 θ_1) g0⁻¹:
//!
//! the reversed chain has joint k = joint 7 − k with its axis turned into
//! the tool frame and negated (the same angle θ_{7−k}), home pose g0⁻¹,
//! and target g_d⁻¹. A joint held at the tool end (joint 7 of a 7-joint
//! chain) moves to the target's side: exp(ζ_7 θ_7) g_d⁻¹, so the reversed
//! chain's constants do not depend on the held value; one held at the base
//! end (joint 1) likewise: g_d⁻¹ exp(ξ_1 θ_1).

use crate::analysis::analytic_ik::solutions::{Branch, HeldJoint, IkSolutions};
use crate::chain::joint::{Joint, JointKind};
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

/// The six joints read from the tool, and their home pose: joint k is
/// `joints[5 − k]` turned into the tool frame of `home_pose` with its axis
/// negated, and the home pose is `home_pose⁻¹`. The reversed chain at
/// θ' = (θ_6, …, θ_1) is the inverse of the chain at θ.
///
/// # Example
///
/// ```
/// use screwgen::__private::reversed_chain;
/// use screwgen::nalgebra::{Matrix3, Vector3};
/// use screwgen::{Chain, Joint, PoeChain, Se3};
///
/// let joints = [
///     Joint::revolute(Vector3::z(), Vector3::zeros()),
///     Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 0.3)),
///     Joint::revolute(Vector3::z(), Vector3::zeros()),
///     Joint::revolute(Vector3::y(), Vector3::new(0.1, 0.0, 0.6)),
///     Joint::revolute(Vector3::z(), Vector3::zeros()),
///     Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 1.0)),
/// ];
/// let home = Se3::from_parts(Matrix3::identity(), Vector3::new(0.1, 0.0, 1.1));
/// let (reversed, reversed_home) = reversed_chain(&joints, &home);
/// let forward = PoeChain::new(joints, home).unwrap();
/// let backward = PoeChain::new(reversed, reversed_home).unwrap();
/// let theta = [0.3, -0.5, 0.9, 1.2, -0.7, 0.4];
/// let mut flipped = theta;
/// flipped.reverse();
/// let inverse = forward.forward_kinematics(&theta).inverse();
/// let reached = backward.forward_kinematics(&flipped);
/// assert!((inverse.to_homogeneous() - reached.to_homogeneous()).amax() < 1e-12);
/// ```
pub fn reversed_chain<T: Real>(
    joints: &[Joint<T>; 6],
    home_pose: &Se3<T>,
) -> ([Joint<T>; 6], Se3<T>) {
    let to_tool = home_pose.rotation.transpose();
    let origin = home_pose.translation;
    let reversed = core::array::from_fn(|k| {
        let joint = &joints[5 - k];
        let point = match joint.kind {
            JointKind::Prismatic => joint.point,
            JointKind::Revolute | JointKind::Helical { .. } => to_tool * (joint.point - origin),
        };
        Joint {
            axis: -(to_tool * joint.axis),
            point,
            ..*joint
        }
    });
    (reversed, home_pose.inverse())
}

/// The solutions of a chain solved read from the tool: each set entry of
/// the reversed chain (θ_6, …, θ_1) put back in the chain's order, the
/// `held` value inserted at its place. The branch labels are swapped to
/// name the chain's own stages: the reversed chain's shoulder stage (its
/// first two joints) is the chain's wrist, and its wrist stage the chain's
/// shoulder.
///
/// # Example
///
/// ```
/// use screwgen::{AnalyticIk, Chain, Kinematics};
///
/// // Axes 1, 2, 3 meet, 5 and 6 meet: a spherical wrist read from the tool.
/// #[derive(Kinematics)]
/// #[chain(
///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
///     revolute(omega = [0, 1, 0], q = [0, 0, 0.3]),
///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
///     revolute(omega = [0, 1, 0], q = [0.1, 0, 0.6]),
///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
///     revolute(omega = [0, 1, 0], q = [0, 0, 1.0]),
///     g0(translation = [0.1, 0, 1.1]),
///     analytic_ik,
/// )]
/// struct Arm;
///
/// let theta = [0.3, -0.5, 0.9, 1.2, -0.7, 0.4];
/// let solutions = Arm.analytic_ik(&Arm.forward_kinematics(&theta), &[]);
/// assert!(solutions.iter().any(|s| s.iter().zip(&theta).all(|(a, b)| (a - b).abs() < 1e-9)));
/// ```
#[inline(always)]
pub fn reversed_solutions<T: Real, const N: usize>(
    solutions: &IkSolutions<T, 6>,
    held: &Option<HeldJoint<T>>,
) -> IkSolutions<T, N> {
    let mut revolute = solutions.revolute_joints();
    revolute.reverse();
    let mut reordered = IkSolutions::empty_holding(revolute, held);
    for entry in solutions.entries() {
        let mut theta = entry.theta;
        theta.reverse();
        let branch = Branch {
            shoulder: entry.branch.wrist,
            elbow: entry.branch.elbow,
            wrist: entry.branch.shoulder,
        };
        reordered.push_holding(theta, entry.exact, branch, held);
    }
    reordered.keep_mark(solutions);
    reordered
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::analytic_ik::classes::{spherical_wrist, Shoulder};
    use crate::chain::serial::chain_trait::Chain;
    use crate::chain::serial::poe::PoeChain;
    use crate::test_util::Lcg;
    use nalgebra::{Matrix3, Vector3};

    /// The Panda's first six joints (PoE at θ = 0) and its flange, joint 7
    /// at 0 folded into the home pose.
    fn panda_six() -> ([Joint<f64>; 6], Se3<f64>) {
        let joints = [
            Joint::revolute(Vector3::z(), Vector3::zeros()),
            Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 0.333)),
            Joint::revolute(Vector3::z(), Vector3::zeros()),
            Joint::revolute(-Vector3::y(), Vector3::new(0.0825, 0.0, 0.649)),
            Joint::revolute(Vector3::z(), Vector3::zeros()),
            Joint::revolute(-Vector3::y(), Vector3::new(0.0, 0.0, 1.033)),
        ];
        let rotation = Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
        (
            joints,
            Se3::from_parts(rotation, Vector3::new(0.088, 0.0, 0.926)),
        )
    }

    #[test]
    fn the_reversed_chain_is_the_inverse() {
        let (joints, home) = panda_six();
        let (reversed, reversed_home) = reversed_chain(&joints, &home);
        let forward = PoeChain::new(joints, home).unwrap();
        let backward = PoeChain::new(reversed, reversed_home).unwrap();
        let mut rng = Lcg::new(5);
        for _ in 0..100 {
            let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let mut flipped = theta;
            flipped.reverse();
            let inverse = forward.forward_kinematics(&theta).inverse();
            let reached = backward.forward_kinematics(&flipped);
            assert!((inverse.to_homogeneous() - reached.to_homogeneous()).amax() < 1e-12);
        }
    }

    /// The generic spherical-wrist solver on the reversed Panda: every exact
    /// solution, put back in order, reaches the target; the source is among them.
    #[test]
    fn the_panda_read_from_the_tool_is_a_spherical_wrist() {
        let (joints, home) = panda_six();
        let (reversed, reversed_home) = reversed_chain(&joints, &home);
        let forward = PoeChain::new(joints, home).unwrap();
        let mut rng = Lcg::new(9);
        for _ in 0..300 {
            let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let target = forward.forward_kinematics(&theta);
            let solved = spherical_wrist(
                &reversed,
                &reversed_home,
                &target.inverse(),
                Shoulder::Intersecting,
            );
            let solutions: IkSolutions<f64, 6> = reversed_solutions(&solved, &None);
            assert_eq!(solutions.len(), solved.len());
            for entry in solutions.entries().iter().filter(|e| e.exact) {
                let reached = forward.forward_kinematics(&entry.theta);
                let error = (reached.to_homogeneous() - target.to_homogeneous()).amax();
                assert!(error < 1e-10, "{theta:?}: {error:e}");
            }
            assert!(solutions.iter().any(|s| {
                s.iter()
                    .zip(&theta)
                    .all(|(a, b)| super::super::solutions::wrap(a - b).abs() < 1e-8)
            }));
        }
    }
}
