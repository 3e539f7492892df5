//! Rotations: the Lie algebra so(3) and its exponential and logarithm.

use nalgebra::{Matrix3, Vector3};

use crate::scalar::real::{constant, epsilon, is_double_precision, Real};

/// The hat map so(3): ω ↦ ω^, the skew-symmetric 3 x 3 matrix with
/// ω^ x = ω × x.
///
/// ```text
///       [  0  -ω3   ω2 ]
/// ω^ =  [  ω3   0  -ω1 ]
///       [ -ω2   ω1   0 ]
/// ```
///
/// # Example
///
/// ```
/// use screwgen::so3_hat;
/// use screwgen::nalgebra::Vector3;
///
/// let omega = Vector3::new(1.0, 2.0, 3.0);
/// let x = Vector3::new(-1.0, 0.5, 4.0);
/// assert_eq!(so3_hat(&omega) * x, omega.cross(&x));
/// ```
#[inline]
pub fn so3_hat<T: Real>(omega: &Vector3<T>) -> Matrix3<T> {
    let zero = T::zero();
    Matrix3::new(
        zero, -omega.z, omega.y, //
        omega.z, zero, -omega.x, //
        -omega.y, omega.x, zero,
    )
}

/// The vee map, inverse of [`so3_hat`]: the ω with ω^ = ½ (M − Mᵀ).
///
/// It reads the skew-symmetric part of `matrix`, so a nearly skew matrix (for
/// example a finite-difference derivative Ṙ Rᵀ) gives its nearest ω.
///
/// # Example
///
/// ```
/// use screwgen::{so3_hat, so3_vee};
/// use screwgen::nalgebra::Vector3;
///
/// let omega = Vector3::new(0.1, -0.2, 0.3);
/// assert_eq!(so3_vee(&so3_hat(&omega)), omega);
/// ```
#[inline]
pub fn so3_vee<T: Real>(matrix: &Matrix3<T>) -> Vector3<T> {
    let half = constant::<T>(0.5);
    Vector3::new(
        (matrix[(2, 1)] - matrix[(1, 2)]) * half,
        (matrix[(0, 2)] - matrix[(2, 0)]) * half,
        (matrix[(1, 0)] - matrix[(0, 1)]) * half,
    )
}

/// The Rodrigues formula: exp(ω^) for a rotation vector ω = θ k (unit axis
/// k, angle θ = ‖ω‖ in radians, right-handed).
///
/// exp(ω^) = I + (sin θ / θ) ω^ + ((1 − cos θ) / θ²) ω^², with the
/// coefficients' Taylor series near θ = 0, so ω = 0 gives I exactly.
///
/// # Example
///
/// ```
/// use screwgen::so3_exp;
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// // A quarter turn about z takes x to y.
/// let r = so3_exp(&Vector3::new(0.0, 0.0, core::f64::consts::FRAC_PI_2));
/// assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-15);
/// assert_eq!(so3_exp(&Vector3::<f64>::zeros()), Matrix3::identity());
/// ```
pub fn so3_exp<T: Real>(omega: &Vector3<T>) -> Matrix3<T> {
    let (a, b, _) = exp_coefficients(omega.norm_squared());
    let hat = so3_hat(omega);
    Matrix3::identity() + hat * a + hat * hat * b
}

/// The logarithm of a rotation matrix: the rotation vector ω = θ k with
/// exp(ω^) = R and angle θ = ‖ω‖ in [0, π].
///
/// The inverse of [`so3_exp`] for ‖ω‖ < π. It is accurate near θ = 0 (a
/// first-order series) and near θ = π, where the axis is read from the
/// symmetric part R + Rᵀ = 2 I + 2 (1 − cos θ)(k kᵀ − I); at θ = π (to
/// rounding), where both ±π k are logarithms, the sign is the one that makes
/// the largest component of k positive. `rotation` must be a rotation matrix (orthonormal,
/// det +1); for other matrices the result is meaningless but finite when the
/// input is.
///
/// # Example
///
/// ```
/// use screwgen::{so3_exp, so3_log};
/// use screwgen::nalgebra::Vector3;
///
/// let omega = Vector3::new(0.3, -1.2, 2.0);
/// assert!((so3_log(&so3_exp(&omega)) - omega).norm() < 1e-12);
/// ```
pub fn so3_log<T: Real>(rotation: &Matrix3<T>) -> Vector3<T> {
    let one = T::one();
    let half = constant::<T>(0.5);
    // sin θ k and cos θ.
    let sin_axis = so3_vee(rotation);
    let sin = sin_axis.norm();
    let cos = (rotation.trace() - one) * half;
    let angle = sin.atan2(cos);
    if cos >= T::zero() {
        // θ in [0, π/2]: ω = (θ / sin θ) sin θ k, θ / sin θ → 1 + θ²/6 at 0.
        let ratio = if angle * angle < constant::<T>(1e-10) {
            one + angle * angle / constant(6.0)
        } else {
            angle / sin
        };
        return sin_axis * ratio;
    }
    // θ in (π/2, π]: k kᵀ = (½ (R + Rᵀ) − cos θ I) / (1 − cos θ); take the
    // column with the largest diagonal entry.
    let symmetric = (rotation + rotation.transpose()) * half - Matrix3::identity() * cos;
    // The column by its fields, not an index (no bounds check: `solve_ik`
    // runs this inside the firmware's no-panic link proof).
    let s = &*symmetric;
    let mut picked = (s.m11, Vector3::new(s.m11, s.m21, s.m31));
    if s.m22 > picked.0 {
        picked = (s.m22, Vector3::new(s.m12, s.m22, s.m32));
    }
    if s.m33 > picked.0 {
        picked = (s.m33, Vector3::new(s.m13, s.m23, s.m33));
    }
    let (diagonal, column) = picked;
    let scale = (diagonal * (one - cos)).sqrt();
    let mut axis: Vector3<T> = column / scale;
    // sin θ ≥ 0, so k points along sin θ k; at θ = π (to rounding) that
    // part is noise and the largest component (the picked column's
    // diagonal entry) is made positive.
    let flip = if sin <= epsilon::<T>() * constant(16.0) {
        diagonal / scale < T::zero()
    } else {
        axis.dot(&sin_axis) < T::zero()
    };
    if flip {
        axis = -axis;
    }
    axis * angle
}

/// The coefficients (sin θ / θ, (1 − cos θ) / θ², (θ − sin θ) / θ³) of the
/// so(3) and se(3) exponentials, from θ², with Taylor series near 0.
pub(crate) fn exp_coefficients<T: Real>(angle_squared: T) -> (T, T, T) {
    let t2 = angle_squared;
    if t2 < series_threshold::<T>() {
        let a = polynomial(
            t2,
            &[1.0, -1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362_880.0],
        );
        let b = polynomial(
            t2,
            &[
                0.5,
                -1.0 / 24.0,
                1.0 / 720.0,
                -1.0 / 40_320.0,
                1.0 / 3_628_800.0,
            ],
        );
        let c = polynomial(
            t2,
            &[
                1.0 / 6.0,
                -1.0 / 120.0,
                1.0 / 5040.0,
                -1.0 / 362_880.0,
                1.0 / 39_916_800.0,
            ],
        );
        (a, b, c)
    } else {
        let angle = t2.sqrt();
        let (sin, _) = angle.sin_cos_of();
        let (half_sin, _) = (angle * constant(0.5)).sin_cos_of();
        // 1 − cos θ = 2 sin²(θ/2), free of cancellation.
        let b = half_sin * half_sin * constant(2.0) / t2;
        (sin / angle, b, (angle - sin) / (t2 * angle))
    }
}

/// The θ² below which the exp and log coefficients use their Taylor series
/// (to θ⁸): θ < 0.1 for f64, θ < 0.5 for f32, where the first omitted term is
/// below 3e-18, respectively 3e-11, of the leading one, and the closed forms
/// have not yet lost digits to cancellation.
pub(crate) fn series_threshold<T: Real>() -> T {
    if is_double_precision::<T>() {
        constant(1e-2)
    } else {
        constant(0.25)
    }
}

/// Σ_k coefficients\[k\] xᵏ, by Horner's rule.
pub(crate) fn polynomial<T: Real>(x: T, coefficients: &[f64]) -> T {
    coefficients
        .iter()
        .rev()
        .fold(T::zero(), |sum, &coefficient| {
            sum * x + constant(coefficient)
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{expm3, random_unit, Rng};
    use nalgebra::Vector3;

    fn is_rotation(r: &Matrix3<f64>, tol: f64) -> bool {
        (r.transpose() * r - Matrix3::identity()).abs().max() < tol && r.determinant() > 0.0
    }

    #[test]
    fn hat_is_cross_product_and_skew() {
        let mut rng = Rng::new(1);
        for _ in 0..20 {
            let w = rng.vector3(3.0);
            let x = rng.vector3(3.0);
            let h = so3_hat(&w);
            assert!((h * x - w.cross(&x)).norm() < 1e-14);
            assert_eq!(h.transpose(), -h);
            assert_eq!(so3_vee(&h), w);
        }
    }

    #[test]
    fn vee_takes_the_skew_part() {
        let w = Vector3::new(1.0, 2.0, 3.0);
        let m = so3_hat(&w) + Matrix3::new(1.0, 2.0, 3.0, 2.0, 5.0, 6.0, 3.0, 6.0, 9.0);
        assert_eq!(so3_vee(&m), w);
    }

    #[test]
    fn exp_matches_matrix_exponential_series() {
        let mut rng = Rng::new(2);
        let mut cases = [Vector3::zeros(); 40];
        for (i, case) in cases.iter_mut().enumerate() {
            // Angles from 1e-9 to 3.1, both sides of the series switch at 0.1.
            let angle = [1e-9, 1e-5, 0.05, 0.0999, 0.1001, 0.7, 2.0, 3.1][i % 8];
            *case = random_unit(&mut rng) * angle;
        }
        for w in cases {
            let expected = expm3(&so3_hat(&w));
            let r = so3_exp(&w);
            assert!((r - expected).abs().max() < 1e-14, "{w:?}");
            assert!(is_rotation(&r, 1e-14));
        }
    }

    #[test]
    fn exp_is_rodrigues_about_coordinate_axes() {
        let t = 0.7f64;
        let (s, c) = (t.sin_cos_of().0, t.sin_cos_of().1);
        let rz = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        assert!((so3_exp(&Vector3::new(0.0, 0.0, t)) - rz).abs().max() < 1e-15);
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c);
        assert!((so3_exp(&Vector3::new(t, 0.0, 0.0)) - rx).abs().max() < 1e-15);
    }

    #[test]
    fn log_inverts_exp_over_the_whole_range() {
        let mut rng = Rng::new(3);
        let pi = core::f64::consts::PI;
        let angles = [
            0.0,
            1e-12,
            1e-7,
            1e-3,
            0.5,
            1.5,
            core::f64::consts::FRAC_PI_2 + 1e-5,
            2.5,
            3.0,
            pi - 1e-4,
            pi - 1e-7,
        ];
        for _ in 0..10 {
            let k = random_unit(&mut rng);
            for &angle in &angles {
                let w = k * angle;
                let back = so3_log(&so3_exp(&w));
                // The axis is sensitive as 1/(π − θ) near π: allow for it.
                let tol = 1e-13 + 1e-15 / (pi - angle);
                assert!((back - w).norm() < tol, "angle {angle}: {back:?} vs {w:?}");
            }
        }
    }

    #[test]
    fn log_at_pi_gives_a_valid_logarithm() {
        let pi = core::f64::consts::PI;
        let mut rng = Rng::new(4);
        let mut axes = [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            -Vector3::x(),
            Vector3::zeros(),
            Vector3::zeros(),
        ];
        axes[4] = random_unit(&mut rng);
        axes[5] = Vector3::new(1.0, -1.0, 0.0).normalize();
        for k in axes {
            let r = so3_exp(&(k * pi));
            let w = so3_log(&r);
            assert!((w.norm() - pi).abs() < 1e-12);
            assert!((so3_exp(&w) - r).abs().max() < 1e-12);
            // ±π k: the same rotation.
            assert!((w - k * pi).norm() < 1e-7 || (w + k * pi).norm() < 1e-7);
        }
        // A half turn about x written out by hand.
        let r = Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
        assert_eq!(so3_log(&r), Vector3::new(pi, 0.0, 0.0));
    }

    #[test]
    fn log_of_identity_is_zero() {
        assert_eq!(so3_log(&Matrix3::<f64>::identity()), Vector3::zeros());
        assert_eq!(so3_log(&Matrix3::<f32>::identity()), Vector3::zeros());
    }

    #[test]
    fn f32_round_trip() {
        let w = Vector3::new(0.3f32, -1.0, 0.5);
        assert!((so3_log(&so3_exp(&w)) - w).norm() < 1e-5);
        let w = Vector3::new(0.0f32, 0.0, core::f32::consts::PI - 1e-3);
        assert!((so3_log(&so3_exp(&w)) - w).norm() < 1e-3);
    }

    #[test]
    fn coefficients_are_continuous_at_the_switch() {
        let below = exp_coefficients(0.01f64 - 1e-15);
        let above = exp_coefficients(0.01f64 + 1e-15);
        assert!((below.0 - above.0).abs() < 1e-14);
        assert!((below.1 - above.1).abs() < 1e-14);
        assert!((below.2 - above.2).abs() < 1e-12);
    }
}
