//! Inverse kinematics of a pose: Newton–Raphson on the body or spatial
//! twist (Modern Robotics' `IKinBody`, `IKinSpace`) and Levenberg–Marquardt,
//! inside the joint limits, with random restarts.
//!
//! `mod.rs` holds the public interface and checks the input; `solver.rs`
//! runs the attempts and restarts; `step.rs` holds one step strategy per
//! [`IkMethod`], chosen once in [`solve`]; `joint_space.rs` is what they
//! ask of a chain, for joint vectors of any nalgebra dimension, so one
//! solver serves [`Chain<N>`] (arrays, no heap) and
//! [`DynChain`](crate::DynChain) (`DVector`s).

use core::cmp::Ordering;
use core::fmt;

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector, SVector, U1, U6};

use crate::analysis::error::IkError;
use crate::chain::serial::chain_trait::Chain;
use crate::geometry::se3::Se3;
use crate::scalar::real::{constant, is_double_precision, to_f64, Real};

#[cfg(feature = "std")]
mod dyn_chain;
mod joint_space;
mod solver;
mod step;
#[cfg(test)]
mod tests;

#[cfg(feature = "std")]
pub use dyn_chain::DynIkSolution;
use joint_space::JointSpace;
use solver::Problem;
use step::{LevenbergMarquardt, NewtonRaphsonBody, NewtonRaphsonSpace};

/// The iteration [`solve_ik`] runs.
///
/// # Example
///
/// ```
/// use screwgen::{IkMethod, IkOptions};
///
/// let options = IkOptions::<f64> { method: IkMethod::NewtonRaphsonBody, ..IkOptions::default() };
/// assert_eq!(options.method, IkMethod::NewtonRaphsonBody);
/// assert_eq!(IkOptions::<f64>::default().method, IkMethod::LevenbergMarquardt);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum IkMethod {
    /// Modern Robotics' `IKinBody`: the body twist of the error
    /// V_b = log(g_e(θ)⁻¹ g_d)^∨ and θ ← θ + J^b(θ)⁺ V_b, with the
    /// pseudo-inverse truncated at the numerical rank tolerance. Quadratic
    /// convergence near a regular solution, no safeguard far from one.
    NewtonRaphsonBody,
    /// Modern Robotics' `IKinSpace`: V_s = Ad_{g_e} V_b and
    /// θ ← θ + J^s(θ)⁺ V_s (the same step as the body form for a square
    /// J, a different least-squares step otherwise).
    NewtonRaphsonSpace,
    /// Levenberg–Marquardt on the error e = [p_d − p; log(R_d Rᵀ)^∨] (position
    /// and rotation errors, base axes) with the hybrid Jacobian:
    /// (Jᵀ J + λ I) Δθ = Jᵀ e with λ = μ (½‖e‖² + 10⁻¹²) (Sugihara 2011's
    /// choice λ ∝ ½‖e‖², which converges quadratically, scaled by μ: a step
    /// that does not lower ‖e‖ is refused and μ grows tenfold, an accepted
    /// one shrinks it). Robust far from the solution and at singularities.
    LevenbergMarquardt,
}

/// Options of [`solve_ik`]. The defaults (`IkOptions::default()`) are
/// Levenberg–Marquardt to 10⁻⁶ m and 10⁻⁶ rad (10⁻⁴ in `f32`), at most
/// a patience of 20 iterations per attempt, 2000 iterations in all and 100
/// random restarts.
///
/// # Example
///
/// Modern Robotics' settings for its `IKinBody` example: pure Newton,
/// 20 iterations, no restarts.
///
/// ```
/// use screwgen::{IkMethod, IkOptions};
///
/// let options = IkOptions {
///     method: IkMethod::NewtonRaphsonBody,
///     position_tolerance: 0.001,
///     orientation_tolerance: 0.01,
///     max_iterations: 20,
///     patience: 20,
///     max_restarts: 0,
///     ..IkOptions::default()
/// };
/// assert_eq!(options.random_seed, IkOptions::<f64>::default().random_seed);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions<T> {
    /// The iteration.
    pub method: IkMethod,
    /// Converged when the tool origin is within this distance of the
    /// target's (metres, or the chain's unit of length).
    pub position_tolerance: T,
    /// ... and the rotation from the tool's orientation to the target's is
    /// at most this angle (radians).
    pub orientation_tolerance: T,
    /// Iterations in all, over every attempt: this bounds the time,
    /// whatever the other options (one iteration is at most one Jacobian,
    /// one N x N or 6 x N solve and one forward kinematics; every attempt
    /// that is not converged at its start takes at least one, the one that
    /// finds it stuck). So `solve_ik` evaluates at most `max_iterations`
    /// Jacobians and `3 max_iterations + 2` forward kinematics; with
    /// `max_iterations == 0` it only checks whether the initial guess is
    /// already a solution.
    pub max_iterations: usize,
    /// Iterations an attempt may take without halving its error ½‖e‖²
    /// before the solver gives up on it and restarts from a random
    /// configuration. An attempt that keeps converging (even slowly, as
    /// near a singularity) goes on; one that wanders or creeps is cut short.
    /// Zero is allowed: every attempt then stops at its first iteration
    /// (which counts), so the solver only samples restart points.
    pub patience: usize,
    /// Random restarts after the first attempt (from the initial guess);
    /// zero for none. Restarts also end when `max_iterations` runs out, so
    /// a huge value is safe.
    pub max_restarts: usize,
    /// Seed of the restarts' pseudo-random generator (SplitMix64): the same
    /// seed gives the same restarts, so results are reproducible.
    pub random_seed: u64,
}

impl<T: Real> Default for IkOptions<T> {
    fn default() -> Self {
        let tolerance = if is_double_precision::<T>() {
            1e-6
        } else {
            1e-4
        };
        IkOptions {
            method: IkMethod::LevenbergMarquardt,
            position_tolerance: constant(tolerance),
            orientation_tolerance: constant(tolerance),
            max_iterations: 2000,
            patience: 20,
            max_restarts: 100,
            random_seed: 0x2545_f491_4f6c_dd1d,
        }
    }
}

/// How [`solve_ik`] ended: converged, or why not.
///
/// When no attempt converged, the status is that of the attempt that came
/// closest.
///
/// # Example
///
/// ```
/// use screwgen::IkStatus;
///
/// assert_eq!(IkStatus::JointLimit { joint: 2 }.to_string(), "stuck against the limit of joint 3");
/// assert!(IkStatus::Converged.is_converged());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum IkStatus {
    /// Within both tolerances.
    Converged,
    /// `max_iterations` ran out while the last attempt was still making
    /// progress.
    IterationLimit,
    /// The attempt stopped making progress (a stationary point of the
    /// error, or `patience` iterations without halving it) with the error
    /// mostly along directions whose singular values are weak (at most
    /// 0.05 σ_1 of the Jacobian over the free joints): at or creeping
    /// towards a singularity, as where the arm stretches out towards a
    /// target out of reach.
    Singular {
        /// The smallest singular value of that Jacobian.
        smallest_singular_value: f64,
    },
    /// The attempt stopped making progress with a joint held at one of its
    /// limits: the target may need that joint beyond its range.
    JointLimit {
        /// The first such joint, from 0.
        joint: usize,
    },
    /// The attempt stopped making progress at a regular configuration: a
    /// local minimum of the error (a chain of fewer than six joints cannot
    /// reach most poses; its best fit ends here).
    LocalMinimum,
}

impl IkStatus {
    /// Whether this is [`IkStatus::Converged`].
    ///
    /// # Example
    ///
    /// ```
    /// assert!(!screwgen::IkStatus::IterationLimit.is_converged());
    /// ```
    pub fn is_converged(&self) -> bool {
        matches!(self, IkStatus::Converged)
    }
}

impl fmt::Display for IkStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            IkStatus::Converged => f.write_str("converged"),
            IkStatus::IterationLimit => f.write_str("hit the iteration cap"),
            IkStatus::Singular {
                smallest_singular_value,
            } => write!(
                f,
                "stuck at a singularity (smallest singular value {smallest_singular_value:e})"
            ),
            IkStatus::JointLimit { joint } => {
                write!(f, "stuck against the limit of joint {}", joint + 1)
            }
            IkStatus::LocalMinimum => f.write_str("stuck in a local minimum of the error"),
        }
    }
}

/// The result of [`solve_ik`] for a [`Chain<N>`]: [`IkSolutionOf`] with
/// the joint values in an `[T; N]`.
///
/// # Example
///
/// ```
/// use screwgen::{solve_ik, Chain, IkOptions, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeChain::new([Joint::prismatic(Vector3::x())], Se3::identity())?;
/// let target = slide.forward_kinematics(&[0.25f64]);
/// let solution = solve_ik(&slide, &target, &[0.0], &IkOptions::default())?;
/// assert!(solution.status.is_converged());
/// assert!((solution.theta[0] - 0.25).abs() <= 1e-6);
/// assert!(solution.position_error <= 1e-6);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub type IkSolution<T, const N: usize> = IkSolutionOf<T, [T; N]>;

/// The result of inverse kinematics: the joint values, how the solver
/// ended, and the remaining error; with the joint values `J` an `[T; N]`
/// ([`IkSolution`], from [`solve_ik`]) or a `Vec<T>` ([`DynIkSolution`],
/// from [`DynChain::solve_ik`](crate::DynChain::solve_ik), feature `std`).
///
/// # Example
///
/// ```
/// use screwgen::{IkSolution, IkSolutionOf, IkStatus};
///
/// fn joints<J: AsRef<[f64]>>(solution: &IkSolutionOf<f64, J>) -> usize {
///     solution.theta.as_ref().len()
/// }
/// let solution: IkSolution<f64, 2> = IkSolutionOf {
///     theta: [0.1, 0.2],
///     status: IkStatus::Converged,
///     position_error: 0.0,
///     orientation_error: 0.0,
///     iterations: 3,
///     restarts: 0,
/// };
/// assert_eq!(joints(&solution), 2);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolutionOf<T: Real, J> {
    /// The joint values found, within the joint limits.
    pub theta: J,
    /// Converged, or why not.
    pub status: IkStatus,
    /// ‖p_d − p(θ)‖, the distance of the tool origin from the target's.
    pub position_error: T,
    /// The angle of the rotation R(θ)ᵀ R_d (radians).
    pub orientation_error: T,
    /// Iterations taken, over all attempts.
    pub iterations: usize,
    /// Random restarts taken.
    pub restarts: usize,
}

/// Joint values θ with g_e(θ) = `target`, from `initial_guess`.
///
/// The method, tolerances, iteration caps and restarts are in `options`
/// (see [`IkMethod`] and [`IkOptions`]). The first attempt starts from
/// `initial_guess` (moved into the joint limits if it is outside them); each
/// restart from a configuration drawn uniformly within the limits (a joint
/// without limits within ±π of its initial value), as TRAC-IK does. The
/// solver returns as soon as an attempt converges; otherwise, after the
/// restarts or the iterations run out, the attempt that came closest.
///
/// **Joint limits** ([`Chain::joint_limits`]) are kept inside the
/// iteration, by a projected step with an active set: a joint at a limit
/// whose error gradient pushes it outward is held fixed (its column is taken
/// out of the step's system), every other step is solved without it, and
/// the new θ is projected onto the limits. Every iterate, and so the
/// answer, lies within the limits.
///
/// No heap, no panic; each iteration costs one forward kinematics, at most
/// one Jacobian and one small solve, so `max_iterations` bounds the time.
///
/// For a chain whose joint count is known only at run time,
/// [`DynChain::solve_ik`](crate::DynChain::solve_ik) (feature `std`) runs
/// this same solver, with the same options and results.
///
/// Errors (invalid input only): [`IkError::Target`] if `target` is not a
/// proper pose, [`IkError::NotFiniteInitialGuess`],
/// [`IkError::InvalidLimits`], [`IkError::InvalidOption`]. Whether it
/// converged is in [`IkSolutionOf::status`].
///
/// # Example
///
/// A target made from a known configuration, solved from another initial
/// guess:
///
/// ```
/// use screwgen::{solve_ik, Chain, IkOptions, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// // A 6R arm (an elbow manipulator with a spherical wrist).
/// let arm = PoeChain::new(
///     [
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 0.3)),
///         Joint::revolute(Vector3::y(), Vector3::new(0.4, 0.0, 0.3)),
///         Joint::revolute(Vector3::x(), Vector3::new(0.8, 0.0, 0.3)),
///         Joint::revolute(Vector3::y(), Vector3::new(0.8, 0.0, 0.3)),
///         Joint::revolute(Vector3::x(), Vector3::new(0.8, 0.0, 0.3)),
///     ],
///     Se3::from_parts(Matrix3::identity(), Vector3::new(0.9, 0.0, 0.3)),
/// )?;
/// let target = arm.forward_kinematics(&[0.3, -0.5, 0.8, 0.2, -0.6, 1.0]);
/// let solution = solve_ik(&arm, &target, &[0.0; 6], &IkOptions::default())?;
/// assert!(solution.status.is_converged(), "{}", solution.status);
/// let reached = arm.forward_kinematics(&solution.theta);
/// assert!((reached.translation - target.translation).norm() <= 1e-6);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn solve_ik<C, T, const N: usize>(
    chain: &C,
    target: &Se3<T>,
    initial_guess: &[T; N],
    options: &IkOptions<T>,
) -> Result<IkSolution<T, N>, IkError>
where
    C: Chain<N, Scalar = T> + ?Sized,
    T: Real,
{
    let initial_guess = SVector::from(*initial_guess);
    let solution = solve(
        chain,
        target,
        &initial_guess,
        &chain.joint_limits(),
        options,
    )?;
    Ok(solution.map_theta(|theta| {
        let [theta] = theta.data.0;
        theta
    }))
}

impl<T: Real, J> IkSolutionOf<T, J> {
    /// The same solution with its joint values converted by `convert`.
    fn map_theta<K>(self, convert: impl FnOnce(J) -> K) -> IkSolutionOf<T, K> {
        IkSolutionOf {
            theta: convert(self.theta),
            status: self.status,
            position_error: self.position_error,
            orientation_error: self.orientation_error,
            iterations: self.iterations,
            restarts: self.restarts,
        }
    }
}

/// The solver for `chain` of any joint dimension, from `initial_guess` and the chain's `limits` (one per joint): checks the
/// rest of the input and runs the method chosen.
fn solve<K, T, D>(
    chain: &K,
    target: &Se3<T>,
    initial_guess: &OVector<T, D>,
    limits: &[Option<[T; 2]>],
    options: &IkOptions<T>,
) -> Result<IkSolutionOf<T, OVector<T, D>>, IkError>
where
    K: JointSpace<T, D> + ?Sized,
    T: Real,
    D: Dim,
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6> + Allocator<D, D>,
{
    let target =
        Se3::try_from_parts(target.rotation, target.translation).map_err(IkError::Target)?;
    check_tolerances(options)?;
    check_initial_guess(initial_guess.as_slice())?;
    check_limits(limits)?;
    let lower = bound(chain.dimension(), limits, |[low, _]| low, f64::NEG_INFINITY);
    let upper = bound(chain.dimension(), limits, |[_, high]| high, f64::INFINITY);
    let problem = Problem {
        chain,
        target,
        lower,
        upper,
        options,
    };
    // The one place the method is chosen.
    Ok(match options.method {
        IkMethod::LevenbergMarquardt => problem.solve(LevenbergMarquardt::new(), initial_guess),
        IkMethod::NewtonRaphsonBody => problem.solve(NewtonRaphsonBody, initial_guess),
        IkMethod::NewtonRaphsonSpace => problem.solve(NewtonRaphsonSpace, initial_guess),
    })
}

/// Both tolerances are numbers ≥ 0 (NaN is refused).
fn check_tolerances<T: Real>(options: &IkOptions<T>) -> Result<(), IkError> {
    for (name, value) in [
        ("position_tolerance", options.position_tolerance),
        ("orientation_tolerance", options.orientation_tolerance),
    ] {
        if !matches!(
            value.partial_cmp(&T::zero()),
            Some(Ordering::Greater | Ordering::Equal)
        ) {
            return Err(IkError::InvalidOption {
                name,
                value: to_f64(value),
            });
        }
    }
    Ok(())
}

fn check_initial_guess<T: Real>(initial_guess: &[T]) -> Result<(), IkError> {
    match initial_guess
        .iter()
        .enumerate()
        .find(|(_, value)| !value.is_finite())
    {
        Some((index, &value)) => Err(IkError::NotFiniteInitialGuess {
            index,
            value: to_f64(value),
        }),
        None => Ok(()),
    }
}

/// The initial guess has one value per joint.
#[cfg(feature = "std")]
fn check_initial_guess_length<T>(initial_guess: &[T], dof: usize) -> Result<(), IkError> {
    if initial_guess.len() == dof {
        Ok(())
    } else {
        Err(IkError::InitialGuessLength {
            expected: dof,
            found: initial_guess.len(),
        })
    }
}

/// The chain's limits are ordered and not NaN.
fn check_limits<T: Real>(limits: &[Option<[T; 2]>]) -> Result<(), IkError> {
    for (index, limit) in limits.iter().enumerate() {
        if let Some([low, high]) = *limit {
            if !matches!(
                low.partial_cmp(&high),
                Some(Ordering::Less | Ordering::Equal)
            ) {
                return Err(IkError::InvalidLimits {
                    index,
                    lower: to_f64(low),
                    upper: to_f64(high),
                });
            }
        }
    }
    Ok(())
}

/// One side of the limits, `side` of each pair, as a vector of `dimension`
/// entries (`unbounded` where a joint has none).
fn bound<T: Real, D: Dim>(
    dimension: D,
    limits: &[Option<[T; 2]>],
    side: fn([T; 2]) -> T,
    unbounded: f64,
) -> OVector<T, D>
where
    DefaultAllocator: Allocator<D>,
{
    OVector::from_fn_generic(dimension, U1, |i, _| match limits.get(i) {
        Some(&Some(pair)) => side(pair),
        _ => constant(unbounded),
    })
}
