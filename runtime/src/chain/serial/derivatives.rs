//! Time derivatives and the kinematic Hessian of the Jacobians, from the
//! Jacobians themselves: in product-of-exponentials form a column moves only
//! by Lie brackets with the columns of the joints before it (J^s) or after it
//! (J^b).
//!
//! - ∂J^s_i/∂θ_k = [J^s_k, J^s_i] for k < i, 0 for k ≥ i, so
//!   d/dt J^s_i = [V^s_{<i}, J^s_i] with V^s_{<i} = Σ_{k<i} J^s_k θ̇_k;
//! - ∂J^b_i/∂θ_k = [J^b_i, J^b_k] for k > i, 0 for k ≤ i, so
//!   d/dt J^b_i = [J^b_i, V^b_{>i}] with V^b_{>i} = Σ_{k>i} J^b_k θ̇_k;
//! - the hybrid Jacobian of a tool point p, column i = [v_i + ω_i × p; ω_i]
//!   for J^s_i = [v_i; ω_i]: ∂/∂θ_k of its linear rows is ω_k × J_p,i for
//!   k ≤ i and ω_i × J_p,k for k > i (symmetric: it is ∂²p/∂θ_i∂θ_k), of its
//!   angular rows ω_k × ω_i for k < i.

use nalgebra::{SMatrix, SVector, Vector3};

use crate::geometry::bracket::se3_bracket;
use crate::geometry::twist::{angular, linear, Twist};
use crate::scalar::real::Real;

/// The acceleration of a point fixed on the tool, a = J_p θ̈ + J̇_p θ̇, in
/// base-frame coordinates, split by where it comes from. Returned by
/// [`Chain::point_acceleration`](crate::Chain::point_acceleration).
///
/// With H_ik = ∂²p/∂θ_i∂θ_k (symmetric), J̇_p θ̇ = Σ_i H_ii θ̇_i² +
/// Σ_{i≠k} H_ik θ̇_i θ̇_k: the squares are the centripetal part, the products
/// of two different joints' rates the Coriolis part.
///
/// # Example
///
/// ```
/// use screwgen::{Chain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// // One joint about z, the tool 2 m along x, turning at 3 rad/s.
/// let arm = PoeChain::new(
///     [Joint::revolute(Vector3::z(), Vector3::zeros())],
///     Se3::from_parts(Matrix3::identity(), Vector3::new(2.0, 0.0, 0.0)),
/// )?;
/// let a = arm.point_acceleration(&[0.0], &[3.0], &[0.0], &Vector3::zeros());
/// // ω² r towards the axis, and nothing else.
/// assert!((a.centripetal - Vector3::new(-18.0, 0.0, 0.0)).norm() < 1e-14);
/// assert_eq!(a.coriolis, Vector3::zeros());
/// let parts = a.from_joint_accelerations + a.centripetal + a.coriolis;
/// assert!((a.total - parts).norm() < 1e-14);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointAcceleration<T: Real> {
    /// a = J_p θ̈ + J̇_p θ̇.
    pub total: Vector3<T>,
    /// J_p θ̈.
    pub from_joint_accelerations: Vector3<T>,
    /// Σ_i H_ii θ̇_i², H_ii = ∂²p/∂θ_i² (for a revolute joint, ω_i × (ω_i × r)).
    pub centripetal: Vector3<T>,
    /// Σ_{i≠k} H_ik θ̇_i θ̇_k: J̇_p θ̇ minus the centripetal part.
    pub coriolis: Vector3<T>,
}

fn column<T: Real, const N: usize>(jacobian: &SMatrix<T, 6, N>, i: usize) -> Twist<T> {
    jacobian.column(i).into_owned()
}

/// d/dt J^s from J^s: column i is [V^s_{<i}, J^s_i].
pub(crate) fn spatial_jacobian_derivative_from_spatial<T: Real, const N: usize>(
    spatial: &SMatrix<T, 6, N>,
    theta_dot: &[T; N],
) -> SMatrix<T, 6, N> {
    let mut derivative = SMatrix::<T, 6, N>::zeros();
    let mut before = Twist::<T>::zeros();
    for (i, &rate) in theta_dot.iter().enumerate() {
        let twist = column(spatial, i);
        derivative.set_column(i, &se3_bracket(&before, &twist));
        before += twist * rate;
    }
    derivative
}

/// d/dt J^b from J^b: column i is [J^b_i, V^b_{>i}].
pub(crate) fn body_jacobian_derivative_from_body<T: Real, const N: usize>(
    body: &SMatrix<T, 6, N>,
    theta_dot: &[T; N],
) -> SMatrix<T, 6, N> {
    let mut derivative = SMatrix::<T, 6, N>::zeros();
    let mut after = Twist::<T>::zeros();
    for (i, &rate) in theta_dot.iter().enumerate().rev() {
        let twist = column(body, i);
        derivative.set_column(i, &se3_bracket(&twist, &after));
        after += twist * rate;
    }
    derivative
}

/// d/dt of the hybrid Jacobian of the point p^s (base-frame coordinates,
/// moving with the tool), from J^s and d/dt J^s: column i is
/// [v̇_i + ω̇_i × p + ω_i × ṗ; ω̇_i] with ṗ = Σ_k (v_k + ω_k × p) θ̇_k.
pub(crate) fn hybrid_jacobian_derivative_from_spatial<T: Real, const N: usize>(
    spatial: &SMatrix<T, 6, N>,
    spatial_derivative: &SMatrix<T, 6, N>,
    point: &Vector3<T>,
    theta_dot: &[T; N],
) -> SMatrix<T, 6, N> {
    let velocity = spatial * SVector::<T, N>::from(*theta_dot);
    let point_velocity = linear(&velocity) + angular(&velocity).cross(point);
    let mut derivative = *spatial_derivative;
    for i in 0..N {
        let (twist, twist_dot) = (column(spatial, i), column(spatial_derivative, i));
        let moved = linear(&twist_dot)
            + angular(&twist_dot).cross(point)
            + angular(&twist).cross(&point_velocity);
        derivative.fixed_view_mut::<3, 1>(0, i).copy_from(&moved);
    }
    derivative
}

/// ∂J^s/∂θ_k for every k: column i of entry k is [J^s_k, J^s_i] for k < i.
pub(crate) fn spatial_jacobian_hessian_from_spatial<T: Real, const N: usize>(
    spatial: &SMatrix<T, 6, N>,
) -> [SMatrix<T, 6, N>; N] {
    core::array::from_fn(|k| {
        let mut slice = SMatrix::<T, 6, N>::zeros();
        let by = column(spatial, k);
        for i in k + 1..N {
            slice.set_column(i, &se3_bracket(&by, &column(spatial, i)));
        }
        slice
    })
}

/// ∂J^b/∂θ_k for every k: column i of entry k is [J^b_i, J^b_k] for i < k.
pub(crate) fn body_jacobian_hessian_from_body<T: Real, const N: usize>(
    body: &SMatrix<T, 6, N>,
) -> [SMatrix<T, 6, N>; N] {
    core::array::from_fn(|k| {
        let mut slice = SMatrix::<T, 6, N>::zeros();
        let by = column(body, k);
        for i in 0..k {
            slice.set_column(i, &se3_bracket(&column(body, i), &by));
        }
        slice
    })
}

/// ∂J_h/∂θ_k for every k, from the hybrid Jacobian J_h = [J_p; J_ω] of a
/// point: column i of entry k is [ω_k × J_p,i; ω_k × ω_i] for k ≤ i and
/// [ω_i × J_p,k; 0] for k > i (the Robotics Toolbox's `hessian0` layout).
pub(crate) fn hybrid_jacobian_hessian_from_hybrid<T: Real, const N: usize>(
    hybrid: &SMatrix<T, 6, N>,
) -> [SMatrix<T, 6, N>; N] {
    core::array::from_fn(|k| {
        let mut slice = SMatrix::<T, 6, N>::zeros();
        let by = column(hybrid, k);
        for i in 0..N {
            let twist = column(hybrid, i);
            let (linear_part, angular_part) = if k <= i {
                (
                    angular(&by).cross(&linear(&twist)),
                    angular(&by).cross(&angular(&twist)),
                )
            } else {
                (angular(&twist).cross(&linear(&by)), Vector3::zeros())
            };
            slice.fixed_view_mut::<3, 1>(0, i).copy_from(&linear_part);
            slice.fixed_view_mut::<3, 1>(3, i).copy_from(&angular_part);
        }
        slice
    })
}

/// The acceleration of the point whose hybrid Jacobian is `hybrid`, split
/// into J_p θ̈, the centripetal part Σ_i ω_i × J_p,i θ̇_i² and the Coriolis
/// part (the rest of J̇_p θ̇, from `hybrid_derivative`).
pub(crate) fn point_acceleration_from_hybrid<T: Real, const N: usize>(
    hybrid: &SMatrix<T, 6, N>,
    hybrid_derivative: &SMatrix<T, 6, N>,
    theta_dot: &[T; N],
    theta_ddot: &[T; N],
) -> PointAcceleration<T> {
    let rates = SVector::<T, N>::from(*theta_dot);
    let bias: Vector3<T> = (hybrid_derivative.fixed_rows::<3>(0) * rates).into_owned();
    let from_joint_accelerations: Vector3<T> =
        (hybrid.fixed_rows::<3>(0) * SVector::<T, N>::from(*theta_ddot)).into_owned();
    let mut centripetal = Vector3::zeros();
    for (i, &rate) in theta_dot.iter().enumerate() {
        let twist = column(hybrid, i);
        centripetal += angular(&twist).cross(&linear(&twist)) * (rate * rate);
    }
    PointAcceleration {
        total: from_joint_accelerations + bias,
        from_joint_accelerations,
        centripetal,
        coriolis: bias - centripetal,
    }
}

#[cfg(test)]
mod tests {
    use crate::chain::serial::chain_trait::Chain;
    use crate::chain::serial::poe::PoeChain;
    use crate::geometry::bracket::se3_ad;
    use crate::test_util::{random_chain, random_vector, Kind, Rng};
    use nalgebra::{SMatrix, SVector, Vector3};

    /// The central-difference step: its truncation error (h² |J'''| / 6) and
    /// rounding error (ε |J| / h) are both near 1e-10 here.
    const STEP: f64 = 1e-6;
    /// What the finite differences are checked to.
    const TOLERANCE: f64 = 1e-7;

    /// f(θ + h θ̇) − f(θ − h θ̇) over 2h: d/dt f(θ(t)) at θ̇.
    fn along<const N: usize, const R: usize>(
        f: impl Fn(&[f64; N]) -> SMatrix<f64, R, N>,
        theta: &[f64; N],
        direction: &[f64; N],
    ) -> SMatrix<f64, R, N> {
        let plus = core::array::from_fn(|i| theta[i] + STEP * direction[i]);
        let minus = core::array::from_fn(|i| theta[i] - STEP * direction[i]);
        (f(&plus) - f(&minus)) / (2.0 * STEP)
    }

    fn unit<const N: usize>(k: usize) -> [f64; N] {
        core::array::from_fn(|i| if i == k { 1.0 } else { 0.0 })
    }

    fn check<const N: usize>(seed: u64, kinds: &[Kind]) {
        let mut rng = Rng::new(seed);
        for _ in 0..8 {
            let chain: PoeChain<f64, N> = random_chain(&mut rng, kinds);
            let theta = random_vector::<N>(&mut rng, 3.0);
            let rates = random_vector::<N>(&mut rng, 2.0);
            let point = rng.vector3(1.0);

            let js_dot = chain.spatial_jacobian_derivative(&theta, &rates);
            let expected = along(|t| chain.spatial_jacobian(t), &theta, &rates);
            assert!((js_dot - expected).amax() < TOLERANCE, "d/dt J^s");
            let jb_dot = chain.body_jacobian_derivative(&theta, &rates);
            let expected = along(|t| chain.body_jacobian(t), &theta, &rates);
            assert!((jb_dot - expected).amax() < TOLERANCE, "d/dt J^b");
            let jh_dot = chain.hybrid_jacobian_derivative(&theta, &rates, &point);
            let expected = along(|t| chain.hybrid_jacobian(t, &point), &theta, &rates);
            assert!((jh_dot - expected).amax() < TOLERANCE, "d/dt J_h");

            // d/dt J^s = Ad_g (ad_{V^b} J^b + d/dt J^b).
            let jb = chain.body_jacobian(&theta);
            let body_velocity = jb * SVector::from(rates);
            let pose = chain.forward_kinematics(&theta);
            let from_body = pose.adjoint() * (se3_ad(&body_velocity) * jb + jb_dot);
            assert!(
                (from_body - js_dot).amax() < 1e-11,
                "J^s = Ad J^b, differentiated"
            );

            // The Hessians against differences of J along each joint, and
            // d/dt J = Σ_k H_k θ̇_k.
            let spatial = chain.spatial_jacobian_hessian(&theta);
            let body = chain.body_jacobian_hessian(&theta);
            let hybrid = chain.hybrid_jacobian_hessian(&theta, &point);
            let (mut js_sum, mut jb_sum, mut jh_sum) =
                (SMatrix::zeros(), SMatrix::zeros(), SMatrix::zeros());
            for k in 0..N {
                let e = unit::<N>(k);
                let expected = along(|t| chain.spatial_jacobian(t), &theta, &e);
                assert!((spatial[k] - expected).amax() < TOLERANCE, "∂J^s/∂θ_{k}");
                let expected = along(|t| chain.body_jacobian(t), &theta, &e);
                assert!((body[k] - expected).amax() < TOLERANCE, "∂J^b/∂θ_{k}");
                let expected = along(|t| chain.hybrid_jacobian(t, &point), &theta, &e);
                assert!((hybrid[k] - expected).amax() < TOLERANCE, "∂J_h/∂θ_{k}");
                js_sum += spatial[k] * rates[k];
                jb_sum += body[k] * rates[k];
                jh_sum += hybrid[k] * rates[k];
            }
            assert!((js_sum - js_dot).amax() < 1e-12, "Σ_k ∂J^s/∂θ_k θ̇_k");
            assert!((jb_sum - jb_dot).amax() < 1e-12, "Σ_k ∂J^b/∂θ_k θ̇_k");
            assert!((jh_sum - jh_dot).amax() < 1e-12, "Σ_k ∂J_h/∂θ_k θ̇_k");

            check_point_acceleration(&chain, &theta, &rates, &mut rng, &point);
        }
    }

    /// a against the second difference of p(θ + θ̇ t + θ̈ t²/2) at t = 0, the
    /// centripetal part against Σ_i θ̇_i² ∂²p/∂θ_i² by second differences.
    fn check_point_acceleration<const N: usize>(
        chain: &PoeChain<f64, N>,
        theta: &[f64; N],
        rates: &[f64; N],
        rng: &mut Rng,
        point: &Vector3<f64>,
    ) {
        let accelerations = random_vector::<N>(rng, 2.0);
        let position = |t: f64, rates: &[f64; N], accelerations: &[f64; N]| {
            let at: [f64; N] =
                core::array::from_fn(|i| theta[i] + rates[i] * t + 0.5 * accelerations[i] * t * t);
            let pose = chain.forward_kinematics(&at);
            pose.rotation * point + pose.translation
        };
        let h = 1e-4;
        let second = |rates: &[f64; N], accelerations: &[f64; N]| {
            (position(h, rates, accelerations) - 2.0 * position(0.0, rates, accelerations)
                + position(-h, rates, accelerations))
                / (h * h)
        };
        let a = chain.point_acceleration(theta, rates, &accelerations, point);
        assert!((a.total - second(rates, &accelerations)).amax() < 1e-5, "a");
        let mut centripetal = Vector3::zeros();
        for k in 0..N {
            let mut rate = [0.0; N];
            rate[k] = rates[k];
            centripetal += second(&rate, &[0.0; N]);
        }
        assert!((a.centripetal - centripetal).amax() < 1e-5, "centripetal");
        let parts = a.from_joint_accelerations + a.centripetal + a.coriolis;
        assert!((parts - a.total).amax() < 1e-12, "the parts add up");
    }

    #[test]
    fn derivatives_match_finite_differences_revolute() {
        check::<6>(11, &[Kind::Revolute]);
    }

    #[test]
    fn derivatives_match_finite_differences_prismatic_and_helical() {
        check::<5>(12, &[Kind::Prismatic, Kind::Helical, Kind::Revolute]);
    }

    #[test]
    fn derivatives_match_finite_differences_mixed() {
        check::<7>(13, &[Kind::Any]);
        check::<1>(14, &[Kind::Any]);
    }

    #[test]
    fn planar_rr_in_closed_form() {
        // J^s = [[0, l1 s1], [0, −l1 c1], 0, 0, 0, [1, 1]]: d/dt column 2 is
        // θ̇1 [l1 c1, l1 s1, 0, 0, 0, 0]. The tip's hybrid column 1 is
        // [−l1 s1 − l2 s12, l1 c1 + l2 c12, 0, 0, 0, 1].
        let (l1, l2) = (1.0, 0.5);
        let arm = PoeChain::new(
            [
                crate::chain::joint::Joint::revolute(Vector3::z(), Vector3::zeros()),
                crate::chain::joint::Joint::revolute(Vector3::z(), Vector3::new(l1, 0.0, 0.0)),
            ],
            crate::geometry::se3::Se3::from_parts(
                nalgebra::Matrix3::identity(),
                Vector3::new(l1 + l2, 0.0, 0.0),
            ),
        )
        .unwrap();
        let (t1, t2, r1, r2): (f64, f64, f64, f64) = (0.3, -0.7, 1.3, -0.4);
        let (s1, c1) = t1.sin_cos();
        let (s12, c12) = (t1 + t2).sin_cos();
        let js_dot = arm.spatial_jacobian_derivative(&[t1, t2], &[r1, r2]);
        let expected = SMatrix::<f64, 6, 2>::from_columns(&[
            SVector::zeros(),
            SVector::from([r1 * l1 * c1, r1 * l1 * s1, 0.0, 0.0, 0.0, 0.0]),
        ]);
        assert!((js_dot - expected).amax() < 1e-15);
        let jh_dot = arm.hybrid_jacobian_derivative(&[t1, t2], &[r1, r2], &Vector3::zeros());
        let r12 = r1 + r2;
        let expected = SMatrix::<f64, 6, 2>::from_columns(&[
            SVector::from([
                -l1 * c1 * r1 - l2 * c12 * r12,
                -l1 * s1 * r1 - l2 * s12 * r12,
                0.0,
                0.0,
                0.0,
                0.0,
            ]),
            SVector::from([-l2 * c12 * r12, -l2 * s12 * r12, 0.0, 0.0, 0.0, 0.0]),
        ]);
        assert!((jh_dot - expected).amax() < 1e-15);
        // The tip's acceleration at θ̈ = 0: centripetal −l1 r1² (c1, s1) −
        // l2 (r1² + r2²) (c12, s12), Coriolis −2 l2 r1 r2 (c12, s12).
        let a = arm.point_acceleration(&[t1, t2], &[r1, r2], &[0.0, 0.0], &Vector3::zeros());
        let centripetal = Vector3::new(
            -l1 * r1 * r1 * c1 - l2 * (r1 * r1 + r2 * r2) * c12,
            -l1 * r1 * r1 * s1 - l2 * (r1 * r1 + r2 * r2) * s12,
            0.0,
        );
        let coriolis = Vector3::new(-2.0 * l2 * r1 * r2 * c12, -2.0 * l2 * r1 * r2 * s12, 0.0);
        assert!((a.centripetal - centripetal).amax() < 1e-14);
        assert!((a.coriolis - coriolis).amax() < 1e-14);
    }
}
