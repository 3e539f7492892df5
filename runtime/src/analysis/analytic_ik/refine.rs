//! The solutions of a chain that is only near its class: a calibrated
//! description whose axes are a hair off parallel or off meeting, accepted
//! by `analytic_ik(angle_tolerance = .., distance_tolerance = ..)`.
//!
//! The class's closed form is exact for the idealised chain only: its
//! solutions miss the chain's own targets by about the deviation times the
//! arm's reach. [`refined`] takes each of them through Newton steps on the
//! chain's own forward kinematics and body Jacobian (θ ← θ + J^b(θ)⁻¹ V_b,
//! V_b = log(g_e(θ)⁻¹ g_d)^∨, over the six solved joints; a held joint keeps
//! its value), which converge quadratically from there; the relations the
//! classification accepted are [`NearRelation`]s, returned by
//! [`AnalyticIk::near_relations`](super::AnalyticIk::near_relations).

use nalgebra::{Matrix6, SMatrix, Vector6};

use crate::analysis::analytic_ik::search::{of_scalar, LEAST_SQUARES_REACH};
use crate::analysis::analytic_ik::solutions::IkSolutions;
use crate::chain::serial::chain_trait::Chain;
use crate::geometry::se3::Se3;
use crate::scalar::real::{constant, epsilon, is_double_precision, Real};

/// Newton steps at most per solution. From a start within 1e-3 (the
/// largest tolerance the attribute accepts, times a reach of about a metre)
/// the error squares each step: 4 reach rounding; the rest are for the
/// ill-conditioned configurations near a singularity, where the idealised
/// chain's solution is farther off.
pub const REFINE_STEPS: usize = 12;

/// Halvings of a step that does not lower the residual before the steps stop.
const HALVINGS: usize = 6;

/// What a [`NearRelation`] says of its axes.
///
/// # Example
///
/// ```
/// use screwgen::NearKind;
///
/// assert_ne!(NearKind::Parallel, NearKind::Meeting);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NearKind {
    /// Two axes parallel; the deviation is the angle between them (radians).
    Parallel,
    /// Two axes meeting; the deviation is the length of their common
    /// perpendicular (the chain's unit of length).
    Meeting,
    /// The third axis through the point where the first two meet (a
    /// spherical wrist's); the deviation is its distance from that point.
    Through,
}

/// A relation of a chain's axes that `analytic_ik` accepted only within the
/// attribute's `angle_tolerance` or `distance_tolerance`, not within the
/// default 1e-8: the compile-time record of what was taken as parallel or
/// meeting, and how far from it the chain as written is.
///
/// # Example
///
/// ```
/// use screwgen::{NearKind, NearRelation};
///
/// let relation = NearRelation { joints: &[2, 3], kind: NearKind::Parallel, deviation: 1.2e-5 };
/// assert_eq!(relation.to_string(), "axes 2 and 3 parallel within 1.2e-5 rad");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearRelation {
    /// The joints, numbered from 1 in the chain (a held joint counted):
    /// two, or three for [`NearKind::Through`].
    pub joints: &'static [usize],
    /// What the classification took the axes for.
    pub kind: NearKind,
    /// How far the chain as written is from it: radians for
    /// [`NearKind::Parallel`], the unit of length otherwise.
    pub deviation: f64,
}

impl core::fmt::Display for NearRelation {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let joint = |i: usize| self.joints.get(i).copied().unwrap_or(0);
        match self.kind {
            NearKind::Parallel => write!(
                f,
                "axes {} and {} parallel within {:e} rad",
                joint(0),
                joint(1),
                self.deviation
            ),
            NearKind::Meeting => write!(
                f,
                "axes {} and {} meeting within {:e}",
                joint(0),
                joint(1),
                self.deviation
            ),
            NearKind::Through => write!(
                f,
                "axis {} through the point where axes {} and {} meet within {:e}",
                joint(2),
                joint(0),
                joint(1),
                self.deviation
            ),
        }
    }
}

/// The distance of the tool origin from the target's and the angle of the
/// rotation between them, whichever is larger, with the body twist of the
/// error log(g⁻¹ g_d)^∨.
fn residual<T: Real>(pose: &Se3<T>, target: &Se3<T>) -> (T, Vector6<T>) {
    let twist = pose.inverse().compose(target).log();
    let angle = twist.fixed_rows::<3>(3).norm();
    let distance = (target.translation - pose.translation).norm();
    (distance.max(angle), twist)
}

/// The Newton step Δθ with J^b Δθ = V_b over the joints other than `held`
/// (six of them); `None` if that square system is singular or the step is
/// not finite.
fn newton_step<T: Real, const N: usize>(
    body_jacobian: &SMatrix<T, 6, N>,
    held: Option<usize>,
    twist: &Vector6<T>,
) -> Option<[T; N]> {
    let solved = (0..N).filter(|&j| Some(j) != held);
    let mut square = Matrix6::zeros();
    for (column, joint) in solved.clone().take(6).enumerate() {
        square.set_column(column, &body_jacobian.column(joint));
    }
    let step = square.lu().solve(twist)?;
    if !step.iter().all(|x| x.is_finite()) {
        return None;
    }
    let mut delta = [T::zero(); N];
    for (row, joint) in solved.take(6).enumerate() {
        delta[joint] = step[row];
    }
    Some(delta)
}

/// `theta` after at most [`REFINE_STEPS`] Newton steps towards `target` on
/// `chain`, and its residual (the larger of the distance and the angle). A
/// step that does not lower the residual is halved, up to [`HALVINGS`]
/// times (near a singularity the idealised chain's solution can be far
/// enough for a full step to overshoot); the steps stop at rounding or when
/// no halving helps.
fn newton<C, T, const N: usize>(
    chain: &C,
    target: &Se3<T>,
    mut theta: [T; N],
    held: Option<usize>,
) -> ([T; N], T)
where
    C: Chain<N, Scalar = T> + ?Sized,
    T: Real,
{
    let rounding = epsilon::<T>() * constant(64.0) * (T::one() + target.translation.norm());
    let mut state = chain.kinematics(&theta);
    let (mut size, mut twist) = residual(&state.pose, target);
    'steps: for _ in 0..REFINE_STEPS {
        if size <= rounding {
            break;
        }
        let Some(mut delta) = newton_step(&state.body_jacobian, held, &twist) else {
            break;
        };
        for _ in 0..=HALVINGS {
            let mut candidate = theta;
            for (value, step) in candidate.iter_mut().zip(&delta) {
                *value += *step;
            }
            let next = chain.kinematics(&candidate);
            let (next_size, next_twist) = residual(&next.pose, target);
            if next_size < size {
                (theta, state, size, twist) = (candidate, next, next_size, next_twist);
                continue 'steps;
            }
            for step in delta.iter_mut() {
                *step *= constant(0.5);
            }
        }
        break;
    }
    (theta, size)
}

/// The closed form's `solutions` of the idealised chain, each refined by
/// Newton steps on `chain` itself towards `target` (joint `held`, if any,
/// kept at its value): the same branches, each solution exact when its
/// residual (the larger of the tool origin's distance from the target's and
/// the angle between their rotations) ends within 1e-10 (1e-4 in `f32`),
/// least squares otherwise (a target out of reach, or a configuration so
/// near a singularity that the steps stall). What the derive's
/// `analytic_ik` returns for a chain accepted within a tolerance.
///
/// # Example
///
/// A planar-shoulder arm whose second and third axes are 1e-5 rad off
/// parallel, solved by the closed form of its idealised class:
///
/// ```
/// use screwgen::{AnalyticIk, Chain, Kinematics, NearKind};
///
/// #[derive(Kinematics)]
/// #[chain(
///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
///     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
///     revolute(omega = [0.00001, 0.99999999995, 0], q = [0.4, 0, 0.1]),
///     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
///     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
///     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
///     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
///     analytic_ik(angle_tolerance = 1e-4),
/// )]
/// struct Arm;
///
/// assert_eq!(Arm.near_relations()[0].kind, NearKind::Parallel);
/// let theta = [0.5, -0.4, 0.9, -0.3, 0.7, 0.2];
/// let target = Arm.forward_kinematics(&theta);
/// let solutions = Arm.analytic_ik(&target, &[]);
/// assert_eq!(solutions.exact_count(), 8);
/// for entry in solutions.entries() {
///     let reached = Arm.forward_kinematics(&entry.theta);
///     assert!((reached.to_homogeneous() - target.to_homogeneous()).amax() < 1e-10);
/// }
/// assert!(solutions.iter().any(|s| s.iter().zip(&theta).all(|(a, b)| (a - b).abs() < 1e-9)));
/// ```
pub fn refined<C, T, const N: usize>(
    chain: &C,
    target: &Se3<T>,
    solutions: &IkSolutions<T, N>,
    held: Option<usize>,
) -> IkSolutions<T, N>
where
    C: Chain<N, Scalar = T> + ?Sized,
    T: Real,
{
    let exact_within: T = constant(if is_double_precision::<T>() {
        1e-10
    } else {
        1e-4
    });
    let near_within: T = of_scalar(LEAST_SQUARES_REACH, 1e-2);
    let mut refined = IkSolutions::empty(solutions.revolute_joints());
    for entry in solutions.entries() {
        let (theta, size) = newton(chain, target, entry.theta, held);
        let exact = size <= exact_within;
        // A root left least squares within reach of the target (as the
        // searches keep theirs): the idealised chain's pair of roots merged
        // into one where the chain's lie a few milliradians apart, next to
        // a singularity; one of them may be missing. (Not a least-squares
        // root of the idealised chain refined to an exact one: the
        // idealised subproblems miss the chain's targets by the deviation,
        // so most of its roots are least squares before the steps.)
        if !exact && size <= near_within {
            refined.mark_near_singularity();
        }
        refined.push(theta, exact, entry.branch);
    }
    refined.keep_mark(solutions);
    refined
}
