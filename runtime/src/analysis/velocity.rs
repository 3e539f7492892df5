//! Velocities of points on the tool, the point and hybrid Jacobians, and
//! twists measured from two poses.

use nalgebra::Vector3;

use crate::geometry::se3::Se3;
use crate::geometry::twist::{angular, linear, Twist};
use crate::scalar::real::Real;

/// The velocity ṗ = ω × p + v of the point p moving with the twist
/// ξ = [v; ω]: the lecture notes' ṗ = ξ^ p in homogeneous coordinates.
///
/// Both frames work, as long as twist and point share one:
/// - ṗ^s = (J^s θ̇)^ p^s: the spatial twist and the point's coordinates in
///   the base frame give its velocity in the base frame;
/// - ṗ^b = (J^b θ̇)^ p^b: the body twist and the point's coordinates in the
///   tool frame give its velocity in tool axes (ṗ^b = Rᵀ ṗ^s).
///
/// # Example
///
/// The planar RR example, tip velocity from J^s (erratum 1: it equals the
/// coordinate Jacobian times θ̇).
///
/// ```
/// use screwgen::{point_velocity, Chain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector2, Vector3};
///
/// let (l1, l2) = (1.0, 0.5);
/// let arm = PoeChain::new(
///     [
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::z(), Vector3::new(l1, 0.0, 0.0)),
///     ],
///     Se3::from_parts(Matrix3::identity(), Vector3::new(l1 + l2, 0.0, 0.0)),
/// )?;
/// let (theta, rate): ([f64; 2], _) = ([0.3, 0.4], Vector2::new(0.5, -1.0));
/// let all = arm.kinematics(&theta);
/// let tip = all.pose.translation;
/// let velocity = point_velocity(&(all.spatial_jacobian * rate), &tip);
/// let (s1, c1) = theta[0].sin_cos();
/// let (s12, c12) = (theta[0] + theta[1]).sin_cos();
/// let expected = Vector3::new(
///     -l1 * s1 * rate[0] - l2 * s12 * (rate[0] + rate[1]),
///     l1 * c1 * rate[0] + l2 * c12 * (rate[0] + rate[1]),
///     0.0,
/// );
/// assert!((velocity - expected).norm() < 1e-15);
///
/// // The same point in the tool frame is its origin; ṗ^b = Rᵀ ṗ^s.
/// let body = point_velocity(&(all.body_jacobian * rate), &Vector3::zeros());
/// assert!((all.pose.rotation * body - velocity).norm() < 1e-15);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[inline]
pub fn point_velocity<T: Real>(twist: &Twist<T>, point: &Vector3<T>) -> Vector3<T> {
    angular(twist).cross(point) + linear(twist)
}

/// The constant spatial twist that takes `before` to `after` in time `dt`:
/// ξ^s = log(g_after g_before⁻¹) / dt, so that g_after = exp(ξ^s dt) g_before.
///
/// As a finite difference it approximates (ġ g⁻¹)^∨: with poses a time h
/// before and after, `spatial_twist_from_poses(&g(t - h), &g(t + h), 2h)`
/// is ξ^s(t) to O(h²). It is the check for J^s θ̇. A `dt` of zero gives
/// infinite or NaN entries.
///
/// # Example
///
/// ```
/// use screwgen::{spatial_twist_from_poses, Chain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::{SVector, Vector3};
///
/// let arm = PoeChain::new(
///     [
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::y(), Vector3::new(1.0, 0.0, 0.0)),
///     ],
///     Se3::identity(),
/// )?;
/// let (theta, rate, h) = ([0.3, -0.7], [0.2, 0.9], 1e-5);
/// let at = |t: f64| arm.forward_kinematics(&[theta[0] + rate[0] * t, theta[1] + rate[1] * t]);
/// let measured = spatial_twist_from_poses(&at(-h), &at(h), 2.0 * h);
/// let predicted = arm.spatial_jacobian(&theta) * SVector::from(rate);
/// assert!((measured - predicted).norm() < 1e-9);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
pub fn spatial_twist_from_poses<T: Real>(before: &Se3<T>, after: &Se3<T>, dt: T) -> Twist<T> {
    (after * before.inverse()).log() / dt
}

/// The constant body twist that takes `before` to `after` in time `dt`:
/// ξ^b = log(g_before⁻¹ g_after) / dt, so that g_after = g_before exp(ξ^b dt).
///
/// As a central difference (poses at t ∓ h, `dt` = 2h) it approximates
/// (g⁻¹ ġ)^∨ = J^b θ̇ to O(h²).
///
/// # Example
///
/// ```
/// use screwgen::{body_twist_from_poses, Se3, Twist};
///
/// let g = Se3::exp(&Twist::new(0.1, 0.2, 0.3, -0.4, 0.5, 0.6));
/// let xi = Twist::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.5);
/// let later = g * Se3::exp(&(xi * 0.1));
/// assert!((body_twist_from_poses(&g, &later, 0.1) - xi).norm() < 1e-14);
/// ```
pub fn body_twist_from_poses<T: Real>(before: &Se3<T>, after: &Se3<T>, dt: T) -> Twist<T> {
    (before.inverse() * after).log() / dt
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::chain_trait::Chain;
    use crate::test_util::{random_chain, Kind, Rng};

    /// Every joint kind in turn.
    const PATTERN: [Kind; 3] = [Kind::Revolute, Kind::Prismatic, Kind::Helical];
    use nalgebra::SVector;

    #[test]
    fn point_jacobian_is_the_derivative_of_the_point() {
        // Central differences of p(θ) = g_e(θ) p^b, an independent route.
        let mut rng = Rng::new(21);
        for _ in 0..20 {
            let chain = random_chain::<5>(&mut rng, &PATTERN);
            let theta: [f64; 5] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let point = rng.vector3(0.5);
            let jacobian = chain.point_jacobian(&theta, &point);
            let h = 1e-6;
            for i in 0..5 {
                let (mut plus, mut minus) = (theta, theta);
                plus[i] += h;
                minus[i] -= h;
                let at = |t: &[f64; 5]| {
                    let g = chain.forward_kinematics(t);
                    g.rotation * point + g.translation
                };
                let derivative = (at(&plus) - at(&minus)) / (2.0 * h);
                assert!((jacobian.column(i) - derivative).norm() < 1e-8);
            }
        }
    }

    #[test]
    fn hybrid_jacobian_gives_point_velocity_and_angular_velocity() {
        let mut rng = Rng::new(22);
        for _ in 0..20 {
            let chain = random_chain::<5>(&mut rng, &PATTERN);
            let theta: [f64; 5] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let rate = SVector::<f64, 5>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let point = rng.vector3(0.5);
            let hybrid = chain.hybrid_jacobian(&theta, &point) * rate;
            // Finite differences of the poses: the spatial twist, then the
            // point's velocity and the angular velocity from it.
            let h = 1e-6;
            let at = |t: f64| {
                let moved: [f64; 5] = core::array::from_fn(|i| theta[i] + rate[i] * t);
                chain.forward_kinematics(&moved)
            };
            let measured = spatial_twist_from_poses(&at(-h), &at(h), 2.0 * h);
            let g = chain.forward_kinematics(&theta);
            let p = g.rotation * point + g.translation;
            let velocity = point_velocity(&measured, &p);
            assert!((hybrid.fixed_rows::<3>(0) - velocity).norm() < 1e-8);
            assert!((hybrid.fixed_rows::<3>(3) - measured.fixed_rows::<3>(3)).norm() < 1e-8);
            // The body route: ṗ^b = (J^b θ̇)^ p^b, then rotated to base axes.
            let body = point_velocity(&(chain.body_jacobian(&theta) * rate), &point);
            assert!((g.rotation * body - velocity).norm() < 1e-8);
        }
    }

    #[test]
    fn body_twist_from_poses_matches_the_body_jacobian() {
        let mut rng = Rng::new(23);
        let chain = random_chain::<5>(&mut rng, &PATTERN);
        let theta: [f64; 5] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let rate = SVector::<f64, 5>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let h = 1e-6;
        let at = |t: f64| {
            let moved: [f64; 5] = core::array::from_fn(|i| theta[i] + rate[i] * t);
            chain.forward_kinematics(&moved)
        };
        let measured = body_twist_from_poses(&at(-h), &at(h), 2.0 * h);
        assert!((chain.body_jacobian(&theta) * rate - measured).norm() < 1e-8);
    }
}
