//! Statics: joint torques from a tool wrench and back.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, SVector};

use crate::analysis::error::JacobianError;
use crate::analysis::svd::{scaled, JacobianSvdOf};
use crate::scalar::real::Real;

/// The joint torques τ = Jᵀ F (N entries; forces for prismatic joints) that
/// balance the wrench F = [f; m] the tool applies to its environment.
///
/// J is M x N: 6 x N (J^s, J^b or the hybrid Jacobian) with F a [`Wrench`](crate::Wrench)
/// [f; m], or a coordinate Jacobian (3 x N from
/// [`Chain::point_jacobian`](crate::Chain::point_jacobian), or the planar
/// arm's 2 x 2) with F the force alone, in the same coordinates.
///
/// Jacobian and wrench must be written in the same frame, with the moment
/// about the Jacobian's reference point: τ = J^{sT} F^s = J^{bT} F^b, with
/// F^s in the base frame (moment about the base origin) and F^b in the
/// tool frame (moment about the tool origin); with the hybrid Jacobian,
/// F in base axes with its moment about the tool point. It follows from
/// the power balance τᵀ θ̇ = Fᵀ ξ.
///
/// Extreme finite input (a wrench of 1e308) gives finite torques whenever
/// the exact torques are in range: if the plain product overflows, it is
/// redone on J and F scaled by powers of two. Only torques that are
/// themselves beyond the range of the scalar come out infinite (this
/// function has no error to return; [`wrench_from_joint_torques`] and the
/// inverse velocity functions report it).
///
/// # Example
///
/// The planar RR example pushing with force f at its tip: τ_1 is the
/// moment of f about the shoulder, τ_2 about the elbow.
///
/// ```
/// use screwgen::{joint_torques, Chain, Joint, PoeChain, Se3, Wrench};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let (l1, l2) = (1.0, 0.5);
/// let arm = PoeChain::new(
///     [
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::z(), Vector3::new(l1, 0.0, 0.0)),
///     ],
///     Se3::from_parts(Matrix3::identity(), Vector3::new(l1 + l2, 0.0, 0.0)),
/// )?;
/// let theta: [f64; 2] = [0.3, 0.4];
/// let (fx, fy) = (2.0, -1.0);
/// // In the tool frame (which turns with the arm by θ1 + θ2), about the tip.
/// let pose = arm.forward_kinematics(&theta);
/// let f = pose.rotation.transpose() * Vector3::new(fx, fy, 0.0);
/// let tau = joint_torques(&arm.body_jacobian(&theta), &Wrench::new(f.x, f.y, f.z, 0.0, 0.0, 0.0));
///
/// let tip = pose.translation;
/// let elbow = Vector3::new(l1 * theta[0].cos(), l1 * theta[0].sin(), 0.0);
/// let moment = |r: Vector3<f64>| r.x * fy - r.y * fx;
/// assert!((tau[0] - moment(tip)).abs() < 1e-14);
/// assert!((tau[1] - moment(tip - elbow)).abs() < 1e-14);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[inline]
pub fn joint_torques<T: Real, R: Dim, C: Dim>(
    jacobian: &OMatrix<T, R, C>,
    wrench: &OVector<T, R>,
) -> OVector<T, C>
where
    DefaultAllocator: Allocator<R> + Allocator<C> + Allocator<R, C>,
{
    let torques = jacobian.tr_mul(wrench);
    if torques.iter().all(|value| value.is_finite())
        || !wrench
            .iter()
            .chain(jacobian.iter())
            .all(|value| value.is_finite())
    {
        return torques;
    }
    // Finite input whose products or sums overflowed: Jᵀ F = s_J s_F
    // (J / s_J)ᵀ (F / s_F), with every entry of the scaled ones below 2.
    let (wrench_scale, wrench) = scaled(wrench);
    let (jacobian_scale, _) = scaled(&SVector::<T, 1>::new(jacobian.amax()));
    (jacobian / jacobian_scale).tr_mul(&wrench) * jacobian_scale * wrench_scale
}

/// The tool wrench F that joint torques τ balance: F = J^{−T} τ for a
/// square, regular Jacobian (the errata's J^{−T}, not J^{−1}), in the
/// Jacobian's frame and coordinates (M x N, see [`joint_torques`]).
///
/// Otherwise the least-squares, least-norm F = (Jᵀ)⁺ τ: with fewer than M
/// joints Jᵀ F = τ has many solutions (wrenches along the directions the
/// arm cannot move in are held by its structure) and this is the smallest;
/// with more than M joints the torques that drive self-motion balance no
/// wrench, and this is the F whose Jᵀ F is nearest τ.
///
/// Errors: [`JacobianError::Singular`] when σ_min(M, N) of J is at most
/// the numerical rank tolerance ([`JacobianSvd::default_tolerance`](crate::JacobianSvd::default_tolerance)): some
/// wrench is then balanced by the structure alone and F is not determined
/// (use [`JacobianSvd::solve_transposed`](crate::JacobianSvd::solve_transposed) for a tolerance of your own);
/// [`JacobianError::NotFinite`] / [`JacobianError::NotFiniteInput`] for
/// NaN or infinite entries; [`JacobianError::NotRepresentable`] if the
/// wrench is beyond the range of the scalar (finite torques of 1e308 give
/// a finite wrench whenever it is in range: the solve is scaled).
///
/// # Example
///
/// ```
/// use screwgen::{joint_torques, wrench_from_joint_torques, Chain, Joint, PoeChain, Se3, Wrench};
/// use screwgen::nalgebra::Vector3;
///
/// // A 6-joint arm: three slides and a spherical wrist.
/// let arm = PoeChain::new(
///     [
///         Joint::prismatic(Vector3::x()),
///         Joint::prismatic(Vector3::y()),
///         Joint::prismatic(Vector3::z()),
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::y(), Vector3::zeros()),
///         Joint::revolute(Vector3::x(), Vector3::zeros()),
///     ],
///     Se3::identity(),
/// )?;
/// let js = arm.spatial_jacobian(&[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
/// let wrench = Wrench::new(1.0, 2.0, 3.0, 0.1, 0.2, 0.3);
/// let tau = joint_torques(&js, &wrench);
/// let back = wrench_from_joint_torques(&js, &tau)?;
/// assert!((back - wrench).norm() < 1e-14);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn wrench_from_joint_torques<T: Real, R: Dim, C: Dim>(
    jacobian: &OMatrix<T, R, C>,
    torques: &OVector<T, C>,
) -> Result<OVector<T, R>, JacobianError>
where
    DefaultAllocator:
        Allocator<R> + Allocator<C> + Allocator<R, R> + Allocator<C, R> + Allocator<R, C>,
{
    let svd = JacobianSvdOf::new(jacobian)?;
    svd.solve_transposed(torques, svd.default_tolerance())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::joint::Joint;
    use crate::chain::serial::chain_trait::Chain;
    use crate::chain::serial::poe::PoeChain;
    use crate::geometry::se3::Se3;
    use crate::geometry::twist::Twist;
    use crate::test_util::{random_chain, Kind, Rng};

    /// Every fourth joint from the second a slide, the others revolute.
    const PATTERN: [Kind; 4] = [
        Kind::Revolute,
        Kind::Prismatic,
        Kind::Revolute,
        Kind::Revolute,
    ];
    use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

    #[test]
    fn spatial_and_body_wrenches_give_the_same_torques() {
        // The same physical wrench in two frames: F^s = Ad_{g⁻¹}ᵀ F^b.
        let mut rng = Rng::new(31);
        for _ in 0..20 {
            let chain = random_chain::<5>(&mut rng, &PATTERN);
            let theta: [f64; 5] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let all = chain.kinematics(&theta);
            let body_wrench = rng.twist(1.0);
            let spatial_wrench = all.pose.transform_wrench(&body_wrench);
            let from_body = joint_torques(&all.body_jacobian, &body_wrench);
            let from_space = joint_torques(&all.spatial_jacobian, &spatial_wrench);
            assert!((from_body - from_space).norm() < 1e-12);
        }
    }

    #[test]
    fn torques_do_the_work_of_the_wrench() {
        // Virtual work against finite differences of the poses: τᵀ θ̇ = Fᵀ ξ.
        let mut rng = Rng::new(32);
        let chain = random_chain::<4>(&mut rng, &PATTERN);
        let theta: [f64; 4] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let rate: [f64; 4] = core::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let h = 1e-6;
        let at =
            |t: f64| chain.forward_kinematics(&core::array::from_fn(|i| theta[i] + rate[i] * t));
        let twist: Twist<f64> =
            crate::analysis::velocity::spatial_twist_from_poses(&at(-h), &at(h), 2.0 * h);
        let wrench = rng.twist(1.0);
        let tau = joint_torques(&chain.spatial_jacobian(&theta), &wrench);
        assert!((tau.dot(&SVector::from(rate)) - wrench.dot(&twist)).abs() < 1e-8);
    }

    #[test]
    fn square_jacobian_inverts_with_the_transpose() {
        let mut rng = Rng::new(33);
        for _ in 0..20 {
            let chain = random_chain::<6>(&mut rng, &PATTERN);
            let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let js = chain.spatial_jacobian(&theta);
            let tau = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let wrench = wrench_from_joint_torques(&js, &tau).unwrap();
            // Against nalgebra's LU of Jᵀ, an independent solver.
            let expected = js.transpose().lu().solve(&tau).unwrap();
            let scale = 1.0 + expected.norm();
            assert!((wrench - expected).norm() < 1e-9 * scale);
            // The notes' slip J⁻¹ τ is a different wrench.
            let slip = js.lu().solve(&tau).unwrap();
            assert!((slip - expected).norm() > 1e-3);
        }
    }

    #[test]
    fn redundant_and_deficient_arms_use_least_squares() {
        let mut rng = Rng::new(34);
        let chain = random_chain::<7>(&mut rng, &PATTERN);
        let theta: [f64; 7] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let js = chain.spatial_jacobian(&theta);
        let tau = SVector::<f64, 7>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let wrench = wrench_from_joint_torques(&js, &tau).unwrap();
        // Normal equations of min ‖Jᵀ F − τ‖: J (Jᵀ F − τ) = 0.
        assert!((js * (js.transpose() * wrench - tau)).norm() < 1e-10);

        let short = random_chain::<3>(&mut rng, &PATTERN);
        let js = short.spatial_jacobian(&[0.1, 0.2, 0.3]);
        let tau = SVector::<f64, 3>::new(0.5, -0.2, 0.1);
        let wrench = wrench_from_joint_torques(&js, &tau).unwrap();
        assert!((js.transpose() * wrench - tau).norm() < 1e-12);
        // Least norm: F lies in the range of J.
        let in_range = js * (js.transpose() * js).try_inverse().unwrap() * js.transpose() * wrench;
        assert!((in_range - wrench).norm() < 1e-10);
    }

    #[test]
    fn singular_jacobian_is_an_error() {
        // Two parallel slides: J has rank 1.
        let chain = PoeChain::new(
            [
                Joint::prismatic(Vector3::x()),
                Joint::prismatic(Vector3::x()),
            ],
            Se3::from_parts(Matrix3::identity(), Vector3::zeros()),
        )
        .unwrap();
        let error = wrench_from_joint_torques(
            &chain.spatial_jacobian(&[0.0, 0.0]),
            &SVector::<f64, 2>::new(1.0, 0.0),
        )
        .unwrap_err();
        assert!(matches!(error, JacobianError::Singular { .. }));
    }

    #[test]
    fn planar_coordinate_jacobian_statics_in_closed_form() {
        // The planar RR example's 2 x 2 coordinate Jacobian. τ = Jᵀ f: τ1 is
        // the moment of the tip force about the shoulder, τ2 about the elbow.
        // f = J^{-T} τ from the 2 x 2 inverse, adj / det with det = l1 l2 sin θ2.
        let (l1, l2) = (1.0, 0.5);
        let mut rng = Rng::new(35);
        for _ in 0..50 {
            let (t1, t2) = (rng.uniform(-3.0, 3.0), rng.uniform(0.2, 2.9));
            let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
            let jacobian =
                Matrix2::new(-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12);
            let force = Vector2::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
            let tau = joint_torques(&jacobian, &force);
            let (x, y) = (l1 * c1 + l2 * c12, l1 * s1 + l2 * s12);
            let moment = |rx: f64, ry: f64| rx * force.y - ry * force.x;
            assert!((tau[0] - moment(x, y)).abs() < 1e-14);
            assert!((tau[1] - moment(x - l1 * c1, y - l1 * s1)).abs() < 1e-14);

            let torques = Vector2::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
            let det = l1 * l2 * t2.sin();
            let (a, b, c, d) = (
                jacobian[(0, 0)],
                jacobian[(0, 1)],
                jacobian[(1, 0)],
                jacobian[(1, 1)],
            );
            // Jᵀ = [[a, c], [b, d]], so J^{-T} = [[d, -c], [-b, a]] / det.
            let expected = Vector2::new(
                d * torques[0] - c * torques[1],
                -b * torques[0] + a * torques[1],
            ) / det;
            let wrench = wrench_from_joint_torques(&jacobian, &torques).unwrap();
            assert!((wrench - expected).norm() < 1e-12 * (1.0 + expected.norm()));
        }
        // Stretched out (θ2 = 0) no force is determined.
        let straight = Matrix2::new(0.0, 0.0, l1 + l2, l2);
        let error = wrench_from_joint_torques(&straight, &Vector2::new(1.0, 0.0)).unwrap_err();
        assert!(matches!(error, JacobianError::Singular { .. }));
    }

    /// Issue 14, item 3: torques of 1e308 gave an infinite wrench with
    /// `Ok`, and the torques of a wrench of 1e308 overflowed in the sums.
    #[test]
    fn extreme_finite_input_gives_the_answer_or_an_error() {
        use nalgebra::{Matrix2x1, Matrix6, Vector1, Vector6};
        let torques = Vector6::repeat(1e308);
        let doubled = Matrix6::<f64>::identity() * 2.0;
        assert_eq!(
            wrench_from_joint_torques(&doubled, &torques).unwrap(),
            Vector6::repeat(5e307)
        );
        let halved = Matrix6::<f64>::identity() * 0.5;
        let error = wrench_from_joint_torques(&halved, &torques).unwrap_err();
        assert_eq!(
            error,
            JacobianError::NotRepresentable {
                name: "wrench",
                index: 0
            }
        );
        // 2 · 1e308 − 1e308 = 1e308: in range, though 2 · 1e308 is not.
        let jacobian = Matrix2x1::new(2.0, -1.0);
        let wrench = Vector2::new(1e308, 1e308);
        assert_eq!(joint_torques(&jacobian, &wrench), Vector1::new(1e308));
        // 1e300 · 3e8 − 1e300 · 2e8 was ∞ − ∞ = NaN; it is 1e308.
        let jacobian = Matrix2x1::new(1e300, -1e300);
        let torque: f64 = joint_torques(&jacobian, &Vector2::new(3e8, 2e8))[0];
        assert!((torque / 1e308 - 1.0).abs() < 1e-15, "{torque:e}");
        // Beyond the range: ∞ (no error to return), not NaN.
        let jacobian = Matrix2x1::new(2.0, 2.0);
        assert_eq!(
            joint_torques(&jacobian, &wrench),
            Vector1::new(f64::INFINITY)
        );
    }
}
