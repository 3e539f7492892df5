//! Twists and wrenches: the Lie algebra se(3) and its dual.

use nalgebra::{Matrix3, Matrix4, Vector3, Vector6};

use crate::geometry::so3::{so3_hat, so3_vee};
use crate::scalar::real::Real;

/// A twist ξ = [v; ω] in se(3), linear part first: `v` is the rows 0..3,
/// `ω` the rows 3..6.
///
/// A joint's twist at the zero configuration is ξ = [−ω × q; ω] (revolute
/// about unit ω through q), [v; 0] (prismatic along unit v) or
/// [−ω × q + h ω; ω] (helical with pitch h). A body velocity ξ^b = (g⁻¹ ġ)^∨
/// is expressed in the tool frame, a spatial velocity ξ^s = (ġ g⁻¹)^∨ in the
/// base frame.
///
/// # Example
///
/// ```
/// use screwgen::Twist;
///
/// // A revolute joint about z through the origin.
/// let xi: Twist<f64> = Twist::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
/// assert_eq!(xi.fixed_rows::<3>(3), screwgen::nalgebra::Vector3::z());
/// ```
pub type Twist<T> = Vector6<T>;

/// A wrench F = [f; m], force first and moment second, dual to [`Twist`]:
/// the power of F on a twist ξ = [v; ω] is Fᵀ ξ = f · v + m · ω.
///
/// Transform wrenches with [`Se3::transform_wrench`](crate::Se3::transform_wrench);
/// joint torques are τ = J^{sT} F^s = J^{bT} F^b.
///
/// # Example
///
/// ```
/// use screwgen::{Twist, Wrench};
///
/// let f: Wrench<f64> = Wrench::new(1.0, 0.0, 0.0, 0.0, 0.0, 2.0);
/// let xi: Twist<f64> = Twist::new(3.0, 0.0, 0.0, 0.0, 0.0, 0.5);
/// assert_eq!(f.dot(&xi), 4.0); // f·v + m·ω
/// ```
pub type Wrench<T> = Vector6<T>;

/// The hat map se(3): ξ = [v; ω] ↦ ξ^ = [[ω^, v], [0, 0]], a 4 x 4 matrix.
///
/// For a point x in homogeneous coordinates, ξ^ [x; 1] = [ω × x + v; 0] is
/// the velocity of the point moving with the twist.
///
/// # Example
///
/// ```
/// use screwgen::{se3_hat, Twist};
/// use screwgen::nalgebra::Vector4;
///
/// let xi = Twist::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
/// let x = Vector4::new(0.0, 2.0, 0.0, 1.0);
/// // ω × x + v = (−2, 0, 0) + (1, 0, 0)
/// assert_eq!(se3_hat(&xi) * x, Vector4::new(-1.0, 0.0, 0.0, 0.0));
/// ```
pub fn se3_hat<T: Real>(twist: &Twist<T>) -> Matrix4<T> {
    let mut matrix = Matrix4::zeros();
    matrix
        .fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&so3_hat(&angular(twist)));
    matrix
        .fixed_view_mut::<3, 1>(0, 3)
        .copy_from(&linear(twist));
    matrix
}

/// The vee map, inverse of [`se3_hat`]: [v; ω] from a 4 x 4 matrix
/// [[ω^, v], [·, ·]].
///
/// ω is read from the skew-symmetric part of the top-left 3 x 3 block (see
/// [`so3_vee`]) and v from the top three entries of the last column; the
/// bottom row is ignored.
///
/// # Example
///
/// ```
/// use screwgen::{se3_hat, se3_vee, Twist};
///
/// let xi = Twist::new(1.0, 2.0, 3.0, 0.1, 0.2, 0.3);
/// assert_eq!(se3_vee(&se3_hat(&xi)), xi);
/// ```
pub fn se3_vee<T: Real>(matrix: &Matrix4<T>) -> Twist<T> {
    let block: Matrix3<T> = matrix.fixed_view::<3, 3>(0, 0).into_owned();
    let v: Vector3<T> = matrix.fixed_view::<3, 1>(0, 3).into_owned();
    from_parts(&v, &so3_vee(&block))
}

/// The linear part v (rows 0..3) of a twist.
#[inline(always)]
pub(crate) fn linear<T: Real>(twist: &Twist<T>) -> Vector3<T> {
    Vector3::new(twist[0], twist[1], twist[2])
}

/// The angular part ω (rows 3..6) of a twist.
#[inline(always)]
pub(crate) fn angular<T: Real>(twist: &Twist<T>) -> Vector3<T> {
    Vector3::new(twist[3], twist[4], twist[5])
}

/// The twist [v; ω].
#[inline(always)]
pub(crate) fn from_parts<T: Real>(v: &Vector3<T>, omega: &Vector3<T>) -> Twist<T> {
    Twist::new(v.x, v.y, v.z, omega.x, omega.y, omega.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::Rng;
    use nalgebra::Vector4;

    #[test]
    fn hat_gives_point_velocity() {
        let mut rng = Rng::new(10);
        for _ in 0..20 {
            let xi = rng.twist(2.0);
            let x = rng.vector3(2.0);
            let velocity = se3_hat(&xi) * Vector4::new(x.x, x.y, x.z, 1.0);
            let expected = angular(&xi).cross(&x) + linear(&xi);
            assert!((velocity.fixed_rows::<3>(0) - expected).norm() < 1e-14);
            assert_eq!(velocity[3], 0.0);
            assert_eq!(
                se3_hat(&xi).row(3).into_owned(),
                nalgebra::RowVector4::zeros()
            );
        }
    }

    #[test]
    fn vee_inverts_hat() {
        let mut rng = Rng::new(11);
        for _ in 0..20 {
            let xi = rng.twist(5.0);
            assert_eq!(se3_vee(&se3_hat(&xi)), xi);
        }
    }

    #[test]
    fn parts_are_linear_then_angular() {
        let xi = Twist::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        assert_eq!(linear(&xi), Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(angular(&xi), Vector3::new(4.0, 5.0, 6.0));
        assert_eq!(from_parts(&linear(&xi), &angular(&xi)), xi);
    }
}
