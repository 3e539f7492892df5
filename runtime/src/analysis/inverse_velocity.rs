//! Inverse velocity kinematics: joint velocities for a desired twist.

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DefaultAllocator, Dim, OMatrix, OVector};

use crate::analysis::error::JacobianError;
use crate::analysis::svd::{check_finite_input, check_representable, JacobianSvdOf};
use crate::scalar::real::{constant, to_f64, Real};

/// θ̇ = J⁻¹ ξ for a square, regular Jacobian (the lecture notes' θ̇ = J^s⁻¹ ξ^s).
///
/// `jacobian` is M x N (6 x 6 for a six-joint arm's J^s, J^b or hybrid
/// Jacobian; 2 x 2 or 3 x 3 for a point Jacobian) and `twist` the desired
/// velocity in the same frame and reference point. Computed through the
/// SVD, so the error says how close to singular J is.
///
/// Errors: [`JacobianError::NotSquare`] when M ≠ N (use
/// [`damped_inverse_velocity`] or [`JacobianSvd::solve`](crate::JacobianSvd::solve));
/// [`JacobianError::Singular`] when σ_min is at most the numerical rank
/// tolerance ([`JacobianSvd::default_tolerance`](crate::JacobianSvd::default_tolerance)) — near a singularity the
/// exact inverse is huge and [`damped_inverse_velocity`] is the one to use;
/// [`JacobianError::NotFinite`], [`JacobianError::NotFiniteInput`];
/// [`JacobianError::NotRepresentable`] if the joint velocity is beyond the
/// range of the scalar (the solve is scaled, so a finite twist of 1e308
/// gives a finite answer whenever it is in range).
///
/// # Example
///
/// ```
/// use screwgen::{inverse_velocity, Chain, Twist};
/// # use screwgen::{Joint, PoeChain, Se3};
/// # use screwgen::nalgebra::Vector3;
/// # let arm = PoeChain::new(
/// #     [
/// #         Joint::prismatic(Vector3::x()),
/// #         Joint::prismatic(Vector3::y()),
/// #         Joint::prismatic(Vector3::z()),
/// #         Joint::revolute(Vector3::z(), Vector3::zeros()),
/// #         Joint::revolute(Vector3::y(), Vector3::zeros()),
/// #         Joint::revolute(Vector3::x(), Vector3::zeros()),
/// #     ],
/// #     Se3::identity(),
/// # )?;
/// // `arm` is a six-joint chain (three slides and a wrist).
/// let theta = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
/// let js = arm.spatial_jacobian(&theta);
/// let wanted = Twist::new(0.1, 0.0, 0.0, 0.0, 0.0, 0.2);
/// let rate = inverse_velocity(&js, &wanted)?;
/// assert!((js * rate - wanted).norm() < 1e-14);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn inverse_velocity<T: Real, R: Dim, C: Dim>(
    jacobian: &OMatrix<T, R, C>,
    twist: &OVector<T, R>,
) -> Result<OVector<T, C>, JacobianError>
where
    DefaultAllocator:
        Allocator<R> + Allocator<C> + Allocator<R, R> + Allocator<C, R> + Allocator<R, C>,
{
    if jacobian.nrows() != jacobian.ncols() {
        return Err(JacobianError::NotSquare {
            rows: jacobian.nrows(),
            columns: jacobian.ncols(),
        });
    }
    let svd = JacobianSvdOf::new(jacobian)?;
    svd.solve(twist, svd.default_tolerance())
        .map_err(|error| match error {
            JacobianError::NotRepresentable { index, .. } => JacobianError::NotRepresentable {
                name: JOINT_VELOCITY,
                index,
            },
            other => other,
        })
}

/// The name of the result in [`JacobianError::NotRepresentable`].
const JOINT_VELOCITY: &str = "joint velocity";

/// How damped least squares damps near a singularity: the numerical
/// filtering of Maciejewski and Klein (1988) as used by Chiaverini (1997),
/// which damps only close to a singularity and only as much as needed.
///
/// With σ_min the smallest singular value of J, ε = `threshold` and
/// λ_max = `max_damping`:
///
/// ```text
/// λ² = 0                                 if σ_min ≥ ε
/// λ² = (1 − (σ_min / ε)²) λ_max²         if σ_min < ε
/// ```
///
/// so λ grows smoothly from 0 at σ_min = ε to λ_max at the singularity,
/// and θ̇ = Σ σ_i / (σ_i² + λ²) v_i u_iᵀ ξ. Far from singularities the
/// solution is exact (J⁺ ξ); at one, the joint speeds stay below
/// ‖ξ‖ / 2λ_max and the twist is tracked in every direction but the lost
/// ones. Both values are in the units of J's singular values (for a 6-row
/// Jacobian, metres per radian for the position-dominated ones). The
/// default, ε = λ_max = 0.04, suits arms about a metre long.
///
/// # Example
///
/// ```
/// use screwgen::Damping;
///
/// let damping = Damping::default();
/// assert_eq!(damping.lambda(1.0), 0.0);
/// assert_eq!(damping.lambda(0.0), 0.04);
/// assert!(damping.lambda(0.02) > 0.0 && damping.lambda(0.02) < 0.04);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Damping<T> {
    /// ε: the smallest singular value below which damping starts.
    pub threshold: T,
    /// λ_max: the damping at a singularity.
    pub max_damping: T,
}

impl<T: Real> Default for Damping<T> {
    fn default() -> Self {
        Damping {
            threshold: constant(0.04),
            max_damping: constant(0.04),
        }
    }
}

impl<T: Real> Damping<T> {
    /// λ for the smallest singular value `smallest_singular_value`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Damping;
    ///
    /// let damping = Damping { threshold: 0.1, max_damping: 0.2 };
    /// // λ² = (1 − 0.25) 0.04
    /// assert!((damping.lambda(0.05) - (0.75f64 * 0.04).sqrt()).abs() < 1e-16);
    /// ```
    pub fn lambda(&self, smallest_singular_value: T) -> T {
        if smallest_singular_value >= self.threshold {
            return T::zero();
        }
        let ratio = smallest_singular_value / self.threshold;
        self.max_damping * (T::one() - ratio * ratio).sqrt()
    }

    fn check(&self) -> Result<(), JacobianError> {
        for (name, value) in [
            ("damping threshold", self.threshold),
            ("max damping", self.max_damping),
        ] {
            if !(value.is_finite() && value >= T::zero()) {
                return Err(JacobianError::InvalidParameter {
                    name,
                    value: to_f64(value),
                });
            }
        }
        Ok(())
    }
}

/// The joint velocity of [`damped_inverse_velocity`] and
/// [`redundant_inverse_velocity`], with the damping it used.
///
/// # Example
///
/// ```
/// use screwgen::{damped_inverse_velocity, Damping};
/// use screwgen::nalgebra::{Matrix2, Vector2};
///
/// let solution = damped_inverse_velocity(
///     &Matrix2::new(1.0, 0.0, 0.0, 0.01),
///     &Vector2::new(0.0, 0.01),
///     &Damping::default(),
/// )?;
/// assert!(solution.damping > 0.0);
/// assert_eq!(solution.smallest_singular_value, 0.01);
/// // Damped: less than the exact θ̇ = (0, 1).
/// assert!(solution.joint_velocity[1] < 1.0);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
pub type DampedVelocity<T, const N: usize> = DampedVelocityOf<T, Const<N>>;

/// [`DampedVelocity`] of a Jacobian whose sizes are known only at run time
/// (a [`DynChain`](crate::DynChain)'s, feature `std`): θ̇ a `DVector`.
///
/// # Example
///
/// ```
/// use screwgen::{damped_inverse_velocity, Damping, DynDampedVelocity};
/// use screwgen::nalgebra::{DMatrix, DVector};
///
/// let jacobian = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 2.0]);
/// let twist = DVector::from_row_slice(&[1.0, 1.0]);
/// let solution: DynDampedVelocity<f64> =
///     damped_inverse_velocity(&jacobian, &twist, &Damping::default())?;
/// assert_eq!(solution.damping, 0.0);
/// assert!((solution.joint_velocity - DVector::from_row_slice(&[1.0, 0.5])).amax() < 1e-15);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
#[cfg(feature = "std")]
pub type DynDampedVelocity<T> = DampedVelocityOf<T, nalgebra::Dyn>;

/// [`DampedVelocity`] for N of any nalgebra dimension (`Dyn` for a
/// [`DynChain`](crate::DynChain)'s Jacobians, with `std`).
///
/// # Example
///
/// ```
/// use screwgen::{damped_inverse_velocity, Damping, DynChain, Joint, Se3};
/// use screwgen::nalgebra::{DVector, Vector3};
///
/// // Three slides along x: the twist [1, 0, 0; 0, 0, 0] shared equally. The
/// // tool cannot move along y, z or turn (σ_min = 0): fully damped, λ = 0.04,
/// // each rate σ/(σ² + λ²) · (1/√3) with σ = √3.
/// let slides = DynChain::new(vec![Joint::prismatic(Vector3::x()); 3], Se3::identity())?;
/// let jacobian = slides.spatial_jacobian(&[0.0; 3]);
/// let twist = DVector::from_row_slice(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// let solution = damped_inverse_velocity(&jacobian, &twist, &Damping::default()).unwrap();
/// assert_eq!((solution.smallest_singular_value, solution.damping), (0.0, 0.04));
/// let rate = 1.0 / (3.0 + 0.04 * 0.04);
/// assert!(solution.joint_velocity.add_scalar(-rate).amax() < 1e-15);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DampedVelocityOf<T: Real, C: Dim>
where
    DefaultAllocator: Allocator<C>,
{
    /// θ̇.
    pub joint_velocity: OVector<T, C>,
    /// The λ used (zero away from singularities).
    pub damping: T,
    /// σ_min(M, N) of the Jacobian.
    pub smallest_singular_value: T,
}

impl<T: Real, const N: usize> Copy for DampedVelocity<T, N> {}

/// θ̇ by damped least squares: θ̇ = Σ σ_i / (σ_i² + λ²) v_i u_iᵀ ξ,
/// which minimizes ‖J θ̇ − ξ‖² + λ² ‖θ̇‖², with λ chosen from σ_min by
/// `damping` (see [`Damping`]).
///
/// Works for any shape: for a square J away from singularities it is
/// J⁻¹ ξ; for a redundant arm (N > M, Panda, iiwa) the least-norm joint
/// velocity; for N < M the least-squares one. Near and at singularities it
/// stays bounded. For redundant arms, see also
/// [`redundant_inverse_velocity`] (a null-space term).
///
/// Errors: [`JacobianError::InvalidParameter`] for a negative or
/// non-finite damping setting; [`JacobianError::NotFinite`] and
/// [`JacobianError::NotFiniteInput`]; [`JacobianError::NotRepresentable`]
/// if the joint velocity is beyond the range of the scalar (the solve is
/// scaled: a finite twist of 1e308 gives a finite answer whenever it is
/// in range).
///
/// # Example
///
/// The planar RR example stretched out (θ2 = 0), asked to move its tip
/// along the arm, which it cannot: the exact inverse fails, damped least
/// squares gives a bounded answer.
///
/// ```
/// use screwgen::{damped_inverse_velocity, inverse_velocity, Damping};
/// use screwgen::nalgebra::{Matrix2, Vector2};
///
/// let (l1, l2) = (1.0, 0.5);
/// // Coordinate Jacobian at θ1 = θ2 = 0.
/// let jacobian = Matrix2::new(0.0, 0.0, l1 + l2, l2);
/// let along_the_arm = Vector2::new(0.1, 0.0);
/// assert!(inverse_velocity(&jacobian, &along_the_arm).is_err());
/// let solution = damped_inverse_velocity(&jacobian, &along_the_arm, &Damping::default())?;
/// assert!(solution.joint_velocity.norm() < 1e-12);
/// assert_eq!(solution.damping, 0.04);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
pub fn damped_inverse_velocity<T: Real, R: Dim, C: Dim>(
    jacobian: &OMatrix<T, R, C>,
    twist: &OVector<T, R>,
    damping: &Damping<T>,
) -> Result<DampedVelocityOf<T, C>, JacobianError>
where
    DefaultAllocator:
        Allocator<R> + Allocator<C> + Allocator<R, R> + Allocator<C, R> + Allocator<R, C>,
{
    damping.check()?;
    check_finite_input("twist", twist)?;
    let svd = JacobianSvdOf::new(jacobian)?;
    let smallest = svd.smallest_singular_value();
    let lambda = damping.lambda(smallest);
    Ok(DampedVelocityOf {
        joint_velocity: check_representable(JOINT_VELOCITY, &svd.solve_damped(twist, lambda))?,
        damping: lambda,
        smallest_singular_value: smallest,
    })
}

/// θ̇ = J^# ξ + (I − J⁺ J) z: the damped least-squares velocity of
/// [`damped_inverse_velocity`] plus the part of a secondary joint velocity
/// `null_space_velocity` (z) that does not move the tool (Liégeois 1977;
/// with damping, Chiaverini 1997).
///
/// For a redundant arm (N > M: Panda, iiwa) z drives the self-motion, for
/// example z = k (θ_rest − θ) to stay near a rest posture or the gradient
/// of a distance to the joint limits; J (I − J⁺ J) z = 0, so the tool's
/// twist is that of the primary solution. The projector uses the singular
/// vectors whose σ exceeds the numerical rank tolerance, so at a
/// singularity the lost directions are free for z too.
///
/// Errors as [`damped_inverse_velocity`] (a non-finite z is named
/// `"null-space velocity"`).
///
/// # Example
///
/// ```
/// use screwgen::{redundant_inverse_velocity, Damping};
/// use screwgen::nalgebra::{Matrix2x3, Vector2, Vector3};
///
/// // Two task rows, three joints.
/// let jacobian = Matrix2x3::new(1.0, 0.0, 1.0, 0.0, 1.0, 1.0);
/// let twist = Vector2::new(0.2, -0.1);
/// let rest = Vector3::new(1.0, 1.0, 1.0);
/// let solution = redundant_inverse_velocity(&jacobian, &twist, &Damping::default(), &rest)?;
/// // The task is met exactly, and the joints moved towards `rest` as far as it allows.
/// assert!((jacobian * solution.joint_velocity - twist).norm() < 1e-15);
/// let plain = redundant_inverse_velocity(&jacobian, &twist, &Damping::default(), &Vector3::zeros())?;
/// assert!((solution.joint_velocity - plain.joint_velocity).norm() > 0.1);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
pub fn redundant_inverse_velocity<T: Real, R: Dim, C: Dim>(
    jacobian: &OMatrix<T, R, C>,
    twist: &OVector<T, R>,
    damping: &Damping<T>,
    null_space_velocity: &OVector<T, C>,
) -> Result<DampedVelocityOf<T, C>, JacobianError>
where
    DefaultAllocator:
        Allocator<R> + Allocator<C> + Allocator<R, R> + Allocator<C, R> + Allocator<R, C>,
{
    damping.check()?;
    check_finite_input("twist", twist)?;
    check_finite_input("null-space velocity", null_space_velocity)?;
    let svd = JacobianSvdOf::new(jacobian)?;
    let smallest = svd.smallest_singular_value();
    let lambda = damping.lambda(smallest);
    let primary = svd.solve_damped(twist, lambda);
    let secondary = svd.project_to_null_space(null_space_velocity, svd.default_tolerance());
    Ok(DampedVelocityOf {
        joint_velocity: check_representable(JOINT_VELOCITY, &(primary + secondary))?,
        damping: lambda,
        smallest_singular_value: smallest,
    })
}

/// A joint-velocity command scaled into the joints' velocity limits: see
/// [`scale_to_velocity_limits`].
///
/// # Example
///
/// ```
/// use screwgen::scale_to_velocity_limits;
/// use screwgen::nalgebra::Vector2;
///
/// let limited = scale_to_velocity_limits(&Vector2::new(4.0, 1.0), &[Some(2.0), None])?;
/// assert_eq!(limited.scale, 0.5);
/// assert_eq!(limited.joint_velocity, Vector2::new(2.0, 0.5));
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
pub type LimitedVelocity<T, const N: usize> = LimitedVelocityOf<T, Const<N>>;

/// [`LimitedVelocity`] of joint rates whose count is known only at run time
/// (a [`DynChain`](crate::DynChain)'s, feature `std`): θ̇ a `DVector`.
///
/// # Example
///
/// ```
/// use screwgen::{scale_to_velocity_limits, DynLimitedVelocity};
/// use screwgen::nalgebra::DVector;
///
/// let rates = DVector::from_row_slice(&[4.0, 1.0]);
/// let limited: DynLimitedVelocity<f64> = scale_to_velocity_limits(&rates, &[Some(2.0), None])?;
/// assert_eq!(limited.scale, 0.5);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
#[cfg(feature = "std")]
pub type DynLimitedVelocity<T> = LimitedVelocityOf<T, nalgebra::Dyn>;

/// [`LimitedVelocity`] for N of any nalgebra dimension (`Dyn` for a
/// [`DynChain`](crate::DynChain)'s joint rates, with `std`).
///
/// # Example
///
/// ```
/// use screwgen::scale_to_velocity_limits;
/// use screwgen::nalgebra::DVector;
///
/// let rates = DVector::from_row_slice(&[2.0, -1.0, 0.5]);
/// let limited = scale_to_velocity_limits(&rates, &[Some(1.0), None, Some(1.0)]).unwrap();
/// assert_eq!(limited.scale, 0.5);
/// assert_eq!(limited.joint_velocity.as_slice(), &[1.0, -0.5, 0.25]);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct LimitedVelocityOf<T: Real, C: Dim>
where
    DefaultAllocator: Allocator<C>,
{
    /// s θ̇: every |θ̇_i| within its limit (to rounding: the binding joint
    /// may land an ulp off it), the direction of θ̇ kept.
    pub joint_velocity: OVector<T, C>,
    /// s, in (0, 1]: 1 when the command was within the limits already.
    pub scale: T,
}

impl<T: Real, const N: usize> Copy for LimitedVelocity<T, N> {}

/// θ̇ scaled uniformly, s θ̇ with the largest s ≤ 1 such that
/// |s θ̇_i| ≤ `limits[i]` for every bounded joint: s = min(1, min_i
/// limit_i / |θ̇_i|). Every joint slows by the same factor, so the command
/// keeps its direction in joint space, and the tool its path (J s θ̇ = s ξ:
/// the same twist, slower), unlike clipping each joint on its own, which
/// turns the motion. `None` is an unbounded joint.
///
/// Use it on the output of [`inverse_velocity`], [`damped_inverse_velocity`]
/// or [`redundant_inverse_velocity`] with [`Chain::joint_velocity_limits`]
/// (a URDF's `<limit velocity>`).
///
/// Errors: [`JacobianError::NotFiniteInput`] for a non-finite rate (named
/// `"joint velocity"`); [`JacobianError::NotPositive`] for a limit that
/// is 0, negative or NaN (named `"velocity limit"`; +∞, like `None`, is
/// unbounded);
/// [`JacobianError::WrongLength`] if `limits` has not one entry per joint
/// (only possible for sizes known at run time: an array `&[Option<T>; N]`
/// for an `SVector<T, N>` always has).
///
/// [`Chain::joint_velocity_limits`]: crate::Chain::joint_velocity_limits
///
/// # Example
///
/// The planar RR arm asked for a fast tip velocity near its stretched pose:
/// the exact joint rates exceed the 2 rad/s limits, and scaled they keep the
/// tip moving the same way, slower.
///
/// ```
/// use screwgen::{inverse_velocity, scale_to_velocity_limits};
/// use screwgen::nalgebra::{Matrix2, Vector2};
///
/// let (l1, l2, t1, t2): (f64, f64, f64, f64) = (1.0, 0.5, 0.3, 0.2);
/// let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
/// let jacobian = Matrix2::new(-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12);
/// let tip_velocity = Vector2::new(0.5, 0.2);
/// let rates = inverse_velocity(&jacobian, &tip_velocity)?;
/// let limited = scale_to_velocity_limits(&rates, &[Some(2.0), Some(2.0)])?;
/// assert!(limited.scale < 1.0);
/// assert!(limited.joint_velocity.amax() <= 2.0);
/// // The same tip direction, at `scale` times the speed.
/// let tip = jacobian * limited.joint_velocity;
/// assert!((tip - tip_velocity * limited.scale).norm() < 1e-14);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
pub fn scale_to_velocity_limits<T: Real, C: Dim>(
    joint_velocity: &OVector<T, C>,
    limits: &[Option<T>],
) -> Result<LimitedVelocityOf<T, C>, JacobianError>
where
    DefaultAllocator: Allocator<C>,
{
    check_finite_input(JOINT_VELOCITY, joint_velocity)?;
    if limits.len() != joint_velocity.len() {
        return Err(JacobianError::WrongLength {
            name: "velocity limits",
            expected: joint_velocity.len(),
            found: limits.len(),
        });
    }
    let mut scale = T::one();
    for (&rate, limit) in joint_velocity.iter().zip(limits) {
        let Some(limit) = *limit else { continue };
        // Not greater than zero, NaN included.
        if limit.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return Err(JacobianError::NotPositive {
                name: "velocity limit",
                value: to_f64(limit),
            });
        }
        // |rate| · scale > limit, without forming limit / |rate| when the
        // rate is within its limit (a zero rate, a huge limit).
        if rate.abs() * scale > limit {
            scale = limit / rate.abs();
        }
    }
    Ok(LimitedVelocityOf {
        joint_velocity: joint_velocity * scale,
        scale,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::chain_trait::Chain;
    use crate::test_util::{random_chain, Kind, Rng};
    use nalgebra::{Matrix2, SVector, Vector2};

    /// The planar arm's coordinate Jacobian (the example's closed form).
    fn planar(l1: f64, l2: f64, t1: f64, t2: f64) -> Matrix2<f64> {
        let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
        Matrix2::new(-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12)
    }

    #[test]
    fn velocity_limits_scale_every_joint_alike() {
        let mut rng = Rng::new(17);
        for _ in 0..500 {
            let rates = nalgebra::SVector::<f64, 4>::from_fn(|_, _| rng.uniform(-10.0, 10.0));
            let limits: [Option<f64>; 4] = core::array::from_fn(|_| {
                (rng.uniform(0.0, 1.0) < 0.7).then(|| rng.uniform(0.1, 5.0))
            });
            let limited = scale_to_velocity_limits(&rates, &limits).unwrap();
            // Within every limit, and tight on one of them unless untouched.
            let mut tight = false;
            for (rate, limit) in limited.joint_velocity.iter().zip(&limits) {
                if let Some(limit) = *limit {
                    assert!(rate.abs() <= limit * (1.0 + 1e-15));
                    tight |= (rate.abs() - limit).abs() <= 1e-12 * limit;
                }
            }
            assert!(tight || limited.scale == 1.0);
            assert!(limited.scale > 0.0 && limited.scale <= 1.0);
            // The direction kept: parallel and the same sense.
            assert_eq!(limited.joint_velocity, rates * limited.scale);
            // The oracle: the largest s of a bisection on "all within limits".
            let within = |s: f64| {
                (0..4).all(|i| limits[i].is_none_or(|limit| (rates[i] * s).abs() <= limit))
            };
            let (mut lo, mut hi) = (0.0, 1.0);
            if within(1.0) {
                lo = 1.0;
            } else {
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    if within(mid) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
            }
            assert!(
                (limited.scale - lo).abs() <= 1e-14,
                "{} vs {lo}",
                limited.scale
            );
        }
    }

    #[test]
    fn velocity_limits_refuse_bad_input() {
        let rates = Vector2::new(1.0, f64::NAN);
        assert!(matches!(
            scale_to_velocity_limits(&rates, &[None, None]),
            Err(JacobianError::NotFiniteInput { index: 1, .. })
        ));
        for bad in [0.0, -1.0, f64::NAN] {
            let error = scale_to_velocity_limits(&Vector2::new(1.0, 1.0), &[Some(1.0), Some(bad)]);
            assert!(matches!(
                error,
                Err(JacobianError::NotPositive {
                    name: "velocity limit",
                    ..
                })
            ));
            let message = error.unwrap_err().to_string();
            assert_eq!(
                message,
                format!("velocity limit must be positive, found {bad}")
            );
        }
        // +∞ is unbounded; tiny and huge rates stay finite.
        let limited = scale_to_velocity_limits(
            &Vector2::new(1e308, 1e-300),
            &[Some(1.0), Some(f64::INFINITY)],
        )
        .unwrap();
        assert!((limited.joint_velocity[0] - 1.0).abs() <= 2.0 * f64::EPSILON);
        assert!(limited.joint_velocity[1] >= 0.0 && limited.joint_velocity[1].is_finite());
        let zero = scale_to_velocity_limits(&Vector2::zeros(), &[Some(1e-300), Some(1.0)]).unwrap();
        assert_eq!(zero.scale, 1.0);
    }

    #[test]
    fn exact_inverse_matches_the_closed_form_inverse() {
        // The 2 x 2 inverse in closed form: adj(J) / det J, det = l1 l2 sin θ2.
        let (l1, l2) = (1.0, 0.5);
        for &(t1, t2) in &[(0.3, 0.4), (-1.0, 2.5), (2.0, -0.2)] {
            let j = planar(l1, l2, t1, t2);
            let det = l1 * l2 * f64::sin(t2);
            let adjugate = Matrix2::new(j[(1, 1)], -j[(0, 1)], -j[(1, 0)], j[(0, 0)]);
            let xi = Vector2::new(0.3, -0.7);
            let expected = adjugate * xi / det;
            let rate = inverse_velocity(&j, &xi).unwrap();
            assert!((rate - expected).norm() < 1e-13);
        }
    }

    #[test]
    fn exact_inverse_refuses_wide_and_singular_jacobians() {
        let error =
            inverse_velocity(&nalgebra::Matrix2x3::<f64>::zeros(), &Vector2::zeros()).unwrap_err();
        assert_eq!(
            error,
            JacobianError::NotSquare {
                rows: 2,
                columns: 3
            }
        );
        assert!(error.to_string().contains("2 x 3"));
        for t2 in [0.0, core::f64::consts::PI] {
            let error =
                inverse_velocity(&planar(1.0, 0.5, 0.3, t2), &Vector2::new(1.0, 0.0)).unwrap_err();
            assert!(matches!(error, JacobianError::Singular { .. }), "{error}");
        }
    }

    #[test]
    fn damping_follows_its_formula() {
        let damping = Damping {
            threshold: 0.1,
            max_damping: 0.05,
        };
        for sigma in [0.0, 0.01, 0.05, 0.0999, 0.1, 0.5] {
            let expected = if sigma >= 0.1 {
                0.0
            } else {
                ((1.0 - (sigma / 0.1f64).powi(2)) * 0.05f64.powi(2)).sqrt()
            };
            assert!((damping.lambda(sigma) - expected).abs() < 1e-15);
        }
        let bad = Damping {
            threshold: -1.0,
            max_damping: 0.05,
        };
        let error =
            damped_inverse_velocity(&Matrix2::identity(), &Vector2::zeros(), &bad).unwrap_err();
        assert_eq!(
            error.to_string(),
            "damping threshold must be finite and not negative, found -1"
        );
    }

    #[test]
    fn damped_solution_solves_the_regularized_normal_equations() {
        // (Jᵀ J + λ² I) θ̇ = Jᵀ ξ, solved by nalgebra's Cholesky: independent.
        let mut rng = Rng::new(41);
        for _ in 0..20 {
            let chain = random_chain::<7>(&mut rng, &[Kind::Revolute]);
            let theta: [f64; 7] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let j = chain.body_jacobian(&theta);
            let xi = rng.twist(1.0);
            let damping = Damping {
                threshold: 10.0,
                max_damping: 0.3,
            };
            let solution = damped_inverse_velocity(&j, &xi, &damping).unwrap();
            let lambda = solution.damping;
            assert!(lambda > 0.0);
            let normal =
                j.transpose() * j + nalgebra::SMatrix::<f64, 7, 7>::identity() * lambda * lambda;
            let expected = normal.cholesky().unwrap().solve(&(j.transpose() * xi));
            assert!((solution.joint_velocity - expected).norm() < 1e-10);
        }
    }

    #[test]
    fn damping_bounds_the_velocity_at_the_singularity() {
        let damping = Damping::default();
        let xi = Vector2::new(0.0, 1.0);
        let mut largest: f64 = 0.0;
        for k in 0..200 {
            let t2 = -0.05 + 0.1 * f64::from(k) / 199.0;
            let j = planar(1.0, 0.5, 0.3, t2);
            let rate = damped_inverse_velocity(&j, &xi, &damping)
                .unwrap()
                .joint_velocity;
            largest = largest.max(rate.norm());
        }
        assert!(
            largest <= 1.0 / (2.0 * damping.max_damping) + 1e-9,
            "{largest}"
        );
    }

    #[test]
    fn null_space_term_does_not_move_the_tool() {
        let mut rng = Rng::new(42);
        for _ in 0..20 {
            let chain = random_chain::<7>(&mut rng, &[Kind::Revolute]);
            let theta: [f64; 7] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let j = chain.spatial_jacobian(&theta);
            let xi = rng.twist(0.5);
            let z = SVector::<f64, 7>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let damping = Damping {
                threshold: 0.0,
                max_damping: 0.0,
            };
            let with = redundant_inverse_velocity(&j, &xi, &damping, &z).unwrap();
            let without = damped_inverse_velocity(&j, &xi, &damping).unwrap();
            assert!((j * with.joint_velocity - xi).norm() < 1e-10);
            let difference = with.joint_velocity - without.joint_velocity;
            assert!((j * difference).norm() < 1e-10);
            // It is z less its part in the row space of J: orthogonal to the rows.
            assert!(difference.norm() > 1e-3);
            for row in 0..6 {
                assert!(j.row(row).transpose().dot(&difference).abs() < 1e-10);
            }
            assert!((difference.dot(&(z - difference))).abs() < 1e-10);
        }
    }

    /// Issue 14, item 3: a twist of 1e308 through a Jacobian of 2 I gave
    /// ∞ (the dot products overflowed) with `Ok`. Now the solves are scaled:
    /// finite when the answer is in range, an error when it is not.
    #[test]
    fn extreme_finite_twists_give_the_answer_or_an_error() {
        use nalgebra::{Matrix1x2, Matrix6, Vector6};
        let twist = Vector6::repeat(1e308);
        let doubled = Matrix6::<f64>::identity() * 2.0;
        let exact = inverse_velocity(&doubled, &twist).unwrap();
        assert_eq!(exact, Vector6::repeat(5e307));
        let damped = damped_inverse_velocity(&doubled, &twist, &Damping::default()).unwrap();
        assert_eq!(damped.joint_velocity, Vector6::repeat(5e307));
        // σ = 1e200: σ² would overflow in σ / (σ² + λ²).
        let huge = Matrix6::<f64>::identity() * 1e200;
        let damped = damped_inverse_velocity(&huge, &twist, &Damping::default()).unwrap();
        assert_eq!(damped.joint_velocity, Vector6::repeat(1e108));
        // The other side: 2e308 is out of range.
        let halved = Matrix6::<f64>::identity() * 0.5;
        let expected = JacobianError::NotRepresentable {
            name: "joint velocity",
            index: 0,
        };
        assert_eq!(inverse_velocity(&halved, &twist).unwrap_err(), expected);
        let error = damped_inverse_velocity(&halved, &twist, &Damping::default()).unwrap_err();
        assert_eq!(error, expected);
        assert_eq!(
            error.to_string(),
            "joint velocity entry 0 is out of the range of the scalar type (it overflows)"
        );
        // The null-space term: z − (z·v) v with z·v = 2.1e308 overflowing.
        let row = Matrix1x2::new(1.0, 1.0);
        let z = Vector2::new(1.5e308, 1.5e308);
        let redundant =
            redundant_inverse_velocity(&row, &nalgebra::Vector1::new(0.0), &Damping::default(), &z)
                .unwrap();
        assert!(
            redundant.joint_velocity.amax() <= 1e293,
            "{}",
            redundant.joint_velocity
        );
        let z = Vector2::new(1.5e308, -1.5e308);
        let error = redundant_inverse_velocity(
            &row,
            &nalgebra::Vector1::new(1e308),
            &Damping::default(),
            &z,
        );
        // 1.5e308 + 0.5e308 along the first joint.
        assert_eq!(
            error.unwrap_err(),
            JacobianError::NotRepresentable {
                name: "joint velocity",
                index: 0
            }
        );
    }
}
