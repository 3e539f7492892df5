//! Coordinate Jacobians of orientation representations: for a pose written
//! x = [p; φ(R)] with φ roll-pitch-yaw, ZYX or ZYZ Euler angles, exponential
//! coordinates or a unit quaternion, ẋ = J_a θ̇ with
//! J_a = blockdiag(I, E(φ)⁻¹) J_h, J_h the hybrid Jacobian of the tool
//! origin ([ṗ; ω], ω in base axes) and ω = E(φ) φ̇ (the Robotics Toolbox's
//! `jacob0_analytical`). Generic over any chain: the generated
//! `hybrid_jacobian` does the kinematics.

use core::fmt;

use nalgebra::{ComplexField, Matrix3, SMatrix, SVector, Vector3, Vector6};

use crate::analysis::error::RepresentationSingularity;
use crate::chain::serial::chain_trait::Chain;
use crate::geometry::so3::{so3_hat, so3_log};
use crate::scalar::real::{constant, epsilon, to_f64, Real};

/// A three-number orientation representation φ(R), for
/// [`analytic_jacobian`]. Rotations are R_x, R_y, R_z about the base axes;
/// ω = E(φ) φ̇ is the angular velocity in base axes.
///
/// # Example
///
/// ```
/// use screwgen::OrientationCoordinates;
///
/// assert_eq!(OrientationCoordinates::RollPitchYaw.to_string(), "roll-pitch-yaw angles");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OrientationCoordinates {
    /// φ = [roll, pitch, yaw] with R = R_z(yaw) R_y(pitch) R_x(roll) (the
    /// Robotics Toolbox's `rpy`, order `zyx`); pitch in [−π/2, π/2],
    /// singular where cos(pitch) = 0.
    RollPitchYaw,
    /// φ = [α, β, γ] with R = R_z(α) R_y(β) R_x(γ): the same rotation as
    /// roll-pitch-yaw, angles in the opposite order; singular where
    /// cos β = 0.
    EulerZyx,
    /// φ = [α, β, γ] with R = R_z(α) R_y(β) R_z(γ), β in [0, π]; singular
    /// where sin β = 0 (the identity among them).
    EulerZyz,
    /// φ = r = θ u with exp(r^) = R ([`so3_log`](crate::so3_log), |r| ≤ π):
    /// E(r) is the left Jacobian of SO(3), singular only at |r| = 2π, which
    /// the principal logarithm never reaches.
    ExponentialCoordinates,
}

impl fmt::Display for OrientationCoordinates {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::RollPitchYaw => "roll-pitch-yaw angles",
            Self::EulerZyx => "euler angles zyx",
            Self::EulerZyz => "euler angles zyz",
            Self::ExponentialCoordinates => "exponential coordinates",
        })
    }
}

/// The pose in a three-number orientation representation and its
/// coordinate Jacobian, from [`analytic_jacobian`].
///
/// # Example
///
/// ```
/// use screwgen::{analytic_jacobian, Joint, OrientationCoordinates, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let arm = PoeChain::new([Joint::revolute(Vector3::z(), Vector3::zeros())], Se3::identity())?;
/// let analytic = analytic_jacobian(&arm, &[0.5_f64], OrientationCoordinates::RollPitchYaw)?;
/// assert!((analytic.coordinates[5] - 0.5).abs() < 1e-15); // the yaw
/// assert!((analytic.jacobian[(5, 0)] - 1.0).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalyticJacobian<T: Real, const N: usize> {
    /// x = [p; φ]: the tool origin in the base frame, then φ(R).
    pub coordinates: Vector6<T>,
    /// ∂x/∂θ = blockdiag(I, E(φ)⁻¹) J_h, 6 x N.
    pub jacobian: SMatrix<T, 6, N>,
}

/// The pose as position and unit quaternion and its coordinate Jacobian,
/// from [`quaternion_jacobian`].
///
/// # Example
///
/// ```
/// use screwgen::{quaternion_jacobian, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let arm = PoeChain::new([Joint::revolute(Vector3::z(), Vector3::zeros())], Se3::identity())?;
/// let q = quaternion_jacobian(&arm, &[0.0_f64]);
/// // q = [1, 0, 0, 0]; q̇ = ½ [0, ω] at the identity.
/// assert_eq!(q.coordinates[3], 1.0);
/// assert!((q.jacobian[(6, 0)] - 0.5).abs() < 1e-15);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuaternionJacobian<T: Real, const N: usize> {
    /// x = [p; w, x, y, z]: the tool origin, then the unit quaternion of R,
    /// scalar first, with w ≥ 0.
    pub coordinates: SVector<T, 7>,
    /// ∂x/∂θ = blockdiag(I, G(q)) J_h, 7 x N, with
    /// q̇ = G(q) ω = ½ [−vᵀ; w I − v^] ω for q = [w; v].
    pub jacobian: SMatrix<T, 7, N>,
}

/// φ(R) and E(φ) (ω = E(φ) φ̇).
fn representation<T: Real>(
    rotation: &Matrix3<T>,
    coordinates: OrientationCoordinates,
) -> (Vector3<T>, Matrix3<T>) {
    let (zero, one) = (T::zero(), T::one());
    let r = rotation;
    match coordinates {
        OrientationCoordinates::RollPitchYaw | OrientationCoordinates::EulerZyx => {
            let alpha = r[(1, 0)].atan2(r[(0, 0)]);
            let beta = (-r[(2, 0)]).atan2((r[(0, 0)] * r[(0, 0)] + r[(1, 0)] * r[(1, 0)]).sqrt());
            let gamma = r[(2, 1)].atan2(r[(2, 2)]);
            let (sa, ca) = alpha.sin_cos_of();
            let (sb, cb) = beta.sin_cos_of();
            // ω = α̇ e_z + β̇ R_z(α) e_y + γ̇ R_z(α) R_y(β) e_x.
            let e = Matrix3::new(zero, -sa, ca * cb, zero, ca, sa * cb, one, zero, -sb);
            match coordinates {
                OrientationCoordinates::EulerZyx => (Vector3::new(alpha, beta, gamma), e),
                _ => {
                    let columns = [e.column(2), e.column(1), e.column(0)];
                    (
                        Vector3::new(gamma, beta, alpha),
                        Matrix3::from_columns(&columns),
                    )
                }
            }
        }
        OrientationCoordinates::EulerZyz => {
            let beta = (r[(0, 2)] * r[(0, 2)] + r[(1, 2)] * r[(1, 2)])
                .sqrt()
                .atan2(r[(2, 2)]);
            let alpha = r[(1, 2)].atan2(r[(0, 2)]);
            let gamma = r[(2, 1)].atan2(-r[(2, 0)]);
            let (sa, ca) = alpha.sin_cos_of();
            let (sb, cb) = beta.sin_cos_of();
            // ω = α̇ e_z + β̇ R_z(α) e_y + γ̇ R_z(α) R_y(β) e_z.
            let e = Matrix3::new(zero, -sa, ca * sb, zero, ca, sa * sb, one, zero, cb);
            (Vector3::new(alpha, beta, gamma), e)
        }
        OrientationCoordinates::ExponentialCoordinates => {
            let log = so3_log(rotation);
            let angle = log.norm();
            let hat = so3_hat(&log);
            // (1 − cos θ)/θ² and (θ − sin θ)/θ³, by their series near 0.
            let (first, second) = if angle < constant(1e-4) {
                let square = angle * angle;
                (
                    constant::<T>(0.5) - square / constant(24.0),
                    constant::<T>(1.0 / 6.0) - square / constant(120.0),
                )
            } else {
                let (sin, cos) = angle.sin_cos_of();
                let square = angle * angle;
                ((one - cos) / square, (angle - sin) / (square * angle))
            };
            (log, Matrix3::identity() + hat * first + hat * hat * second)
        }
    }
}

/// The pose of `chain` at `theta` in the representation `coordinates`, and
/// its coordinate Jacobian J_a = blockdiag(I, E(φ)⁻¹) J_h (6 x N, rows
/// [ṗ; φ̇]), with J_h the hybrid Jacobian of the tool origin.
///
/// # Errors
///
/// [`RepresentationSingularity`] where |det E(φ)| ≤ √ε (ε the scalar's
/// machine epsilon): gimbal lock of Euler angles, cos(pitch) = 0 for
/// roll-pitch-yaw and ZYX, sin β = 0 for ZYZ. Never an infinite or NaN
/// Jacobian.
///
/// # Example
///
/// Roll-pitch-yaw of a wrist: away from pitch ±π/2 each angle's rate
/// follows from θ̇; at pitch π/2 the error says so.
///
/// ```
/// use screwgen::{analytic_jacobian, Joint, OrientationCoordinates, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let wrist = PoeChain::new(
///     [
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::y(), Vector3::zeros()),
///         Joint::revolute(Vector3::x(), Vector3::zeros()),
///     ],
///     Se3::identity(),
/// )?;
/// // R = R_z(θ1) R_y(θ2) R_x(θ3): roll-pitch-yaw is [θ3, θ2, θ1], J_a swaps them.
/// let analytic = analytic_jacobian(&wrist, &[0.3_f64, 0.2, 0.1], OrientationCoordinates::RollPitchYaw)?;
/// assert!((analytic.coordinates.fixed_rows::<3>(3) - Vector3::new(0.1, 0.2, 0.3)).norm() < 1e-15);
/// assert!((analytic.jacobian[(3, 2)] - 1.0).abs() < 1e-14);
/// assert!((analytic.jacobian[(5, 0)] - 1.0).abs() < 1e-14);
/// let locked = [0.3, core::f64::consts::FRAC_PI_2, 0.1];
/// assert!(analytic_jacobian(&wrist, &locked, OrientationCoordinates::RollPitchYaw).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn analytic_jacobian<C: Chain<N>, const N: usize>(
    chain: &C,
    theta: &[C::Scalar; N],
    coordinates: OrientationCoordinates,
) -> Result<AnalyticJacobian<C::Scalar, N>, RepresentationSingularity> {
    let pose = chain.forward_kinematics(theta);
    let (phi, e) = representation(&pose.rotation, coordinates);
    let determinant = e.determinant();
    let singular = RepresentationSingularity {
        coordinates,
        determinant: to_f64(determinant),
    };
    // A NaN determinant (from a NaN θ) is singular too.
    let tolerance = epsilon::<C::Scalar>().sqrt();
    let regular = determinant.abs().partial_cmp(&tolerance) == Some(core::cmp::Ordering::Greater);
    if !regular {
        return Err(singular);
    }
    let inverse = e.try_inverse().ok_or(singular)?;
    let mut jacobian = chain.hybrid_jacobian(theta, &Vector3::zeros());
    let rates = inverse * jacobian.fixed_rows::<3>(3);
    jacobian.fixed_rows_mut::<3>(3).copy_from(&rates);
    let mut x = Vector6::zeros();
    x.fixed_rows_mut::<3>(0).copy_from(&pose.translation);
    x.fixed_rows_mut::<3>(3).copy_from(&phi);
    Ok(AnalyticJacobian {
        coordinates: x,
        jacobian,
    })
}

/// The pose of `chain` at `theta` as position and unit quaternion
/// [p; w, x, y, z] (w ≥ 0), and its coordinate Jacobian
/// blockdiag(I, G(q)) J_h (7 x N), q̇ = G(q) ω = ½ [−vᵀ; w I − v^] ω. A unit
/// quaternion has no singular orientation; its sign flips where w passes
/// 0 (the representation's choice of w ≥ 0).
///
/// # Example
///
/// ```
/// use screwgen::{quaternion_jacobian, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// // A turn θ about z is q = [cos θ/2, 0, 0, sin θ/2]: dq/dθ = ½ [−sin θ/2, 0, 0, cos θ/2].
/// let arm = PoeChain::new([Joint::revolute(Vector3::z(), Vector3::zeros())], Se3::identity())?;
/// let t: f64 = 0.8;
/// let q = quaternion_jacobian(&arm, &[t]);
/// assert!((q.coordinates[3] - (t / 2.0).cos()).abs() < 1e-15);
/// assert!((q.jacobian[(3, 0)] + 0.5 * (t / 2.0).sin()).abs() < 1e-15);
/// assert!((q.jacobian[(6, 0)] - 0.5 * (t / 2.0).cos()).abs() < 1e-15);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
pub fn quaternion_jacobian<C: Chain<N>, const N: usize>(
    chain: &C,
    theta: &[C::Scalar; N],
) -> QuaternionJacobian<C::Scalar, N> {
    let pose = chain.forward_kinematics(theta);
    let rotation = nalgebra::Rotation3::from_matrix_unchecked(pose.rotation);
    let mut quaternion = nalgebra::UnitQuaternion::from_rotation_matrix(&rotation).into_inner();
    if quaternion.w < nalgebra::zero() {
        quaternion = -quaternion;
    }
    let (w, v) = (quaternion.w, quaternion.imag());
    let half: C::Scalar = constant(0.5);
    let mut g = SMatrix::<C::Scalar, 4, 3>::zeros();
    g.fixed_rows_mut::<1>(0).copy_from(&(-v.transpose() * half));
    g.fixed_rows_mut::<3>(1)
        .copy_from(&((Matrix3::identity() * w - so3_hat(&v)) * half));
    let hybrid = chain.hybrid_jacobian(theta, &Vector3::zeros());
    let mut jacobian = SMatrix::<C::Scalar, 7, N>::zeros();
    jacobian
        .fixed_rows_mut::<3>(0)
        .copy_from(&hybrid.fixed_rows::<3>(0));
    jacobian
        .fixed_rows_mut::<4>(3)
        .copy_from(&(g * hybrid.fixed_rows::<3>(3)));
    let mut x = SVector::<C::Scalar, 7>::zeros();
    x.fixed_rows_mut::<3>(0).copy_from(&pose.translation);
    x[3] = w;
    x.fixed_rows_mut::<3>(4).copy_from(&v);
    QuaternionJacobian {
        coordinates: x,
        jacobian,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{random_chain, Kind, Rng};

    const ALL: [OrientationCoordinates; 4] = [
        OrientationCoordinates::RollPitchYaw,
        OrientationCoordinates::EulerZyx,
        OrientationCoordinates::EulerZyz,
        OrientationCoordinates::ExponentialCoordinates,
    ];

    /// J_a against central differences (h = 1e-6) of the representation of
    /// g_e(θ), at random configurations away from singularities and from the
    /// angles' ±π wrap.
    #[test]
    fn analytic_jacobians_match_differences_of_the_representation() {
        let mut rng = Rng::new(21);
        let mut checked = [0usize; 4];
        for _ in 0..60 {
            let chain: crate::chain::serial::poe::PoeChain<f64, 5> =
                random_chain(&mut rng, &[Kind::Any]);
            let theta: [f64; 5] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            for (c, &coordinates) in ALL.iter().enumerate() {
                let Ok(analytic) = analytic_jacobian(&chain, &theta, coordinates) else {
                    continue;
                };
                let phi = analytic.coordinates.fixed_rows::<3>(3).into_owned();
                if phi.amax() > 2.8 || analytic.jacobian.amax() > 50.0 {
                    continue; // near a wrap of an angle or a singularity
                }
                let h = 1e-6;
                for k in 0..5 {
                    let (mut plus, mut minus) = (theta, theta);
                    plus[k] += h;
                    minus[k] -= h;
                    let at = |t: &[f64; 5]| {
                        analytic_jacobian(&chain, t, coordinates)
                            .unwrap()
                            .coordinates
                    };
                    let expected = (at(&plus) - at(&minus)) / (2.0 * h);
                    let found = analytic.jacobian.column(k).into_owned();
                    assert!(
                        (found - expected).amax() < 1e-6,
                        "{coordinates}: column {k}: {found} vs {expected}"
                    );
                }
                checked[c] += 1;
            }
        }
        assert!(checked.iter().all(|&n| n >= 10), "checked {checked:?}");
    }

    #[test]
    fn quaternion_jacobian_matches_differences() {
        let mut rng = Rng::new(22);
        for _ in 0..20 {
            let chain: crate::chain::serial::poe::PoeChain<f64, 6> =
                random_chain(&mut rng, &[Kind::Any]);
            let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let q = quaternion_jacobian(&chain, &theta);
            let h = 1e-6;
            for k in 0..6 {
                let (mut plus, mut minus) = (theta, theta);
                plus[k] += h;
                minus[k] -= h;
                // The same sign as at θ (w ≥ 0 flips it where w crosses 0).
                let aligned = |t: &[f64; 6]| {
                    let x = quaternion_jacobian(&chain, t).coordinates;
                    let dot: f64 = (3..7).map(|i| x[i] * q.coordinates[i]).sum();
                    let mut x = x;
                    if dot < 0.0 {
                        for i in 3..7 {
                            x[i] = -x[i];
                        }
                    }
                    x
                };
                let expected = (aligned(&plus) - aligned(&minus)) / (2.0 * h);
                assert!((q.jacobian.column(k) - expected).amax() < 1e-7);
            }
            assert!((q.coordinates.fixed_rows::<4>(3).norm() - 1.0).abs() < 1e-14);
        }
    }

    #[test]
    fn gimbal_lock_is_an_error_not_infinity() {
        let wrist = |last: Vector3<f64>| {
            crate::chain::serial::poe::PoeChain::new(
                [
                    crate::chain::joint::Joint::revolute(Vector3::z(), Vector3::zeros()),
                    crate::chain::joint::Joint::revolute(Vector3::y(), Vector3::zeros()),
                    crate::chain::joint::Joint::revolute(last, Vector3::zeros()),
                ],
                crate::geometry::se3::Se3::identity(),
            )
            .unwrap()
        };
        let zyx = wrist(Vector3::x());
        let half_pi = core::f64::consts::FRAC_PI_2;
        for coordinates in [
            OrientationCoordinates::RollPitchYaw,
            OrientationCoordinates::EulerZyx,
        ] {
            let error = analytic_jacobian(&zyx, &[0.3, half_pi, 0.2], coordinates).unwrap_err();
            assert!(error.determinant.abs() < 1e-8, "{coordinates}: {error}");
        }
        let wrist = wrist(Vector3::z());
        let error = analytic_jacobian(&wrist, &[0.3, 0.0, 0.2], OrientationCoordinates::EulerZyz);
        assert!(error.is_err());
        // Exponential coordinates are regular there, and ZYZ away from β = 0.
        let fine = analytic_jacobian(
            &wrist,
            &[0.3, 0.0, 0.2],
            OrientationCoordinates::ExponentialCoordinates,
        );
        assert!(fine.unwrap().jacobian.amax() < 10.0);
        let zyz =
            analytic_jacobian(&wrist, &[0.3, 0.5, 0.2], OrientationCoordinates::EulerZyz).unwrap();
        assert!((zyz.coordinates.fixed_rows::<3>(3) - Vector3::new(0.3, 0.5, 0.2)).amax() < 1e-14);
        // A NaN configuration is reported, not propagated.
        assert!(analytic_jacobian(
            &wrist,
            &[f64::NAN, 0.5, 0.2],
            OrientationCoordinates::EulerZyz
        )
        .is_err());
    }
}
