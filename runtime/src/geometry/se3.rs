//! Rigid-body poses, elements of SE(3).

use core::ops::Mul;

use nalgebra::{
    Isometry3, Matrix3, Matrix4, Point3, Rotation3, Translation3, UnitQuaternion, Vector3,
};

use crate::geometry::error::PoseError;
use crate::geometry::so3::{exp_coefficients, polynomial, series_threshold, so3_hat, so3_log};
use crate::geometry::twist::{angular, from_parts, linear, Twist};
use crate::scalar::real::{constant, to_f64, tolerance, Real};

/// A rigid-body pose g = (R, p) in SE(3): rotation `R` (3 x 3, orthonormal,
/// det +1) and translation `p`, acting on points as x ↦ R x + p.
///
/// As a homogeneous matrix, g = [[R, p], [0, 1]]. A pose g_ab maps
/// coordinates in frame b to coordinates in frame a; poses compose by
/// matrix product, g_ac = g_ab g_bc (`g_ab * g_bc`). Twists act on it through
/// [`Se3::exp`], [`Se3::log`] and the adjoint (see
/// [`Se3::adjoint`]), all in the ordering ξ = [v; ω].
///
/// With the `serde` feature a pose is the map
/// `{ "rotation": [[r11, r12, r13], [r21, r22, r23], [r31, r32, r33]], "translation": [x, y, z] }`
/// (rotation by rows); when reading, both keys are optional (identity, zero),
/// other keys are errors, and the rotation is checked as by
/// [`Se3::try_from_parts`].
///
/// # Example
///
/// ```
/// use screwgen::Se3;
/// use screwgen::nalgebra::{Matrix3, Point3, Vector3};
///
/// let g = Se3::from_parts(Matrix3::identity(), Vector3::new(1.0, 2.0, 3.0));
/// assert_eq!(g.transform_point(&Point3::origin()), Point3::new(1.0, 2.0, 3.0));
/// assert_eq!(g * g.inverse(), Se3::identity());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Se3<T: Real> {
    /// The rotation R.
    pub rotation: Matrix3<T>,
    /// The translation p.
    pub translation: Vector3<T>,
}

impl<T: Real> Se3<T> {
    /// The pose with rotation `rotation` and translation `translation`.
    ///
    /// `rotation` is taken as given: it must be a rotation matrix. Use
    /// [`Se3::try_from_parts`] to check it.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Se3;
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let g = Se3::from_parts(Matrix3::identity(), Vector3::<f64>::x());
    /// assert_eq!(g.translation, Vector3::x());
    /// ```
    #[inline(always)]
    pub fn from_parts(rotation: Matrix3<T>, translation: Vector3<T>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// The pose (R, p), after checking that every entry is finite and that R
    /// is a rotation: |RᵀR − I| ≤ tolerance entrywise (`1e-9` for `f64`,
    /// `1e-5` for `f32`) and det R > 0.
    ///
    /// R is kept as given, not re-orthonormalized.
    ///
    /// # Errors
    ///
    /// [`PoseError::NotFinite`], [`PoseError::NotOrthonormal`] or
    /// [`PoseError::Reflection`], for the first problem found.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{PoseError, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// assert!(Se3::try_from_parts(Matrix3::identity(), Vector3::<f64>::x()).is_ok());
    /// let skewed = Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    /// assert!(matches!(
    ///     Se3::try_from_parts(skewed, Vector3::zeros()),
    ///     Err(PoseError::NotOrthonormal { .. })
    /// ));
    /// ```
    pub fn try_from_parts(
        rotation: Matrix3<T>,
        translation: Vector3<T>,
    ) -> Result<Self, PoseError> {
        for row in 0..3 {
            for column in 0..3 {
                check_finite(rotation[(row, column)], row, column)?;
            }
            check_finite(translation[row], row, 3)?;
        }
        let tolerance = tolerance::<T>();
        let deviation = (rotation.transpose() * rotation - Matrix3::identity()).amax();
        if !deviation.is_finite() || deviation > tolerance {
            return Err(PoseError::NotOrthonormal {
                deviation: to_f64(deviation),
                tolerance: to_f64(tolerance),
            });
        }
        let determinant = rotation.determinant();
        if determinant <= T::zero() {
            return Err(PoseError::Reflection {
                determinant: to_f64(determinant),
            });
        }
        Ok(Self::from_parts(rotation, translation))
    }

    /// The identity pose (I, 0).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Se3;
    /// use screwgen::nalgebra::Matrix4;
    ///
    /// assert_eq!(Se3::<f64>::identity().to_homogeneous(), Matrix4::identity());
    /// ```
    pub fn identity() -> Self {
        Self::from_parts(Matrix3::identity(), Vector3::zeros())
    }

    /// The 4 x 4 homogeneous matrix [[R, p], [0, 1]].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Se3;
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let g = Se3::from_parts(Matrix3::identity(), Vector3::new(1.0, 2.0, 3.0));
    /// let m = g.to_homogeneous();
    /// assert_eq!((m[(0, 3)], m[(1, 3)], m[(2, 3)], m[(3, 3)]), (1.0, 2.0, 3.0, 1.0));
    /// ```
    pub fn to_homogeneous(&self) -> Matrix4<T> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        m
    }

    /// The pose of a 4 x 4 homogeneous matrix [[R, p], [0, 1]], after
    /// checking it: every entry finite, bottom row [0, 0, 0, 1] and R a
    /// rotation, within the tolerance of [`Se3::try_from_parts`].
    ///
    /// # Errors
    ///
    /// The first [`PoseError`] found.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{PoseError, Se3};
    /// use screwgen::nalgebra::{Matrix4, Vector3};
    ///
    /// let m = Matrix4::new_translation(&Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(Se3::from_homogeneous(&m).unwrap().translation, Vector3::x());
    /// let sheared = Matrix4::new_nonuniform_scaling(&Vector3::new(1.0, 2.0, 1.0));
    /// assert!(matches!(Se3::from_homogeneous(&sheared), Err(PoseError::NotOrthonormal { .. })));
    /// ```
    pub fn from_homogeneous(matrix: &Matrix4<T>) -> Result<Self, PoseError> {
        for column in 0..4 {
            check_finite(matrix[(3, column)], 3, column)?;
        }
        let tolerance = tolerance::<T>();
        let bottom = [
            matrix[(3, 0)],
            matrix[(3, 1)],
            matrix[(3, 2)],
            matrix[(3, 3)] - T::one(),
        ];
        if bottom.iter().any(|entry| entry.abs() > tolerance) {
            return Err(PoseError::BottomRow {
                found: [
                    to_f64(matrix[(3, 0)]),
                    to_f64(matrix[(3, 1)]),
                    to_f64(matrix[(3, 2)]),
                    to_f64(matrix[(3, 3)]),
                ],
            });
        }
        Self::try_from_parts(
            matrix.fixed_view::<3, 3>(0, 0).into_owned(),
            matrix.fixed_view::<3, 1>(0, 3).into_owned(),
        )
    }

    /// The exponential map se(3) → SE(3): exp(ξ^) for the twist ξ = [v; ω]
    /// (pass ξ θ to move θ along a joint's twist ξ).
    ///
    /// In closed form, with θ = ‖ω‖: R = exp(ω^) (Rodrigues) and p = V v,
    /// V = I + ((1 − cos θ)/θ²) ω^ + ((θ − sin θ)/θ³) ω^², with Taylor series
    /// of the coefficients near θ = 0; for ω = 0 it is the translation (I, v).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Twist};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// // Half a turn about the z axis through (1, 0, 0): the origin goes to (2, 0, 0).
    /// let q = Vector3::new(1.0, 0.0, 0.0);
    /// let omega = Vector3::z();
    /// let v = -omega.cross(&q);
    /// let xi = Twist::new(v.x, v.y, v.z, omega.x, omega.y, omega.z);
    /// let g = Se3::exp(&(xi * core::f64::consts::PI));
    /// assert!((g.translation - Vector3::new(2.0, 0.0, 0.0)).norm() < 1e-15);
    ///
    /// // ω = 0: a pure translation.
    /// let g = Se3::exp(&Twist::new(1.0, 2.0, 3.0, 0.0, 0.0, 0.0));
    /// assert_eq!(g.translation, Vector3::new(1.0, 2.0, 3.0));
    /// ```
    pub fn exp(twist: &Twist<T>) -> Self {
        let v = linear(twist);
        let omega = angular(twist);
        let (a, b, c) = exp_coefficients(omega.norm_squared());
        let omega_v = omega.cross(&v);
        let omega_omega_v = omega.cross(&omega_v);
        let hat = so3_hat(&omega);
        let rotation = Matrix3::identity() + hat * a + hat * hat * b;
        Self::from_parts(rotation, v + omega_v * b + omega_omega_v * c)
    }

    /// The logarithm SE(3) → se(3): the twist ξ = [v; ω] with exp(ξ^) = g and
    /// ‖ω‖ = θ in [0, π].
    ///
    /// ω = log(R) as in [`so3_log`](crate::so3_log) (robust near θ = 0 and
    /// θ = π), and v = V⁻¹ p with
    /// V⁻¹ = I − ½ ω^ + ((1 − (θ/2) cot(θ/2)) / θ²) ω^², a series near 0.
    /// It inverts [`Se3::exp`] for ‖ω‖ < π; for a pure translation it is
    /// [p; 0].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Twist};
    ///
    /// let xi = Twist::new(0.1, -0.4, 0.3, 0.5, 1.0, -2.0);
    /// assert!((Se3::exp(&xi).log() - xi).norm() < 1e-12);
    /// ```
    pub fn log(&self) -> Twist<T> {
        let one = T::one();
        let omega = so3_log(&self.rotation);
        let t2 = omega.norm_squared();
        // d = (1 − (θ/2) cot(θ/2)) / θ²
        let d = if t2 < series_threshold::<T>() {
            polynomial(
                t2,
                &[
                    1.0 / 12.0,
                    1.0 / 720.0,
                    1.0 / 30_240.0,
                    1.0 / 1_209_600.0,
                    1.0 / 47_900_160.0,
                ],
            )
        } else {
            let half = t2.sqrt() * constant(0.5);
            let (sin, cos) = half.sin_cos_of();
            (one - half * cos / sin) / t2
        };
        let p = self.translation;
        let omega_p = omega.cross(&p);
        let v = p - omega_p * constant::<T>(0.5) + omega.cross(&omega_p) * d;
        from_parts(&v, &omega)
    }

    /// The inverse pose g⁻¹ = (Rᵀ, −Rᵀ p).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Twist};
    ///
    /// let g = Se3::exp(&Twist::new(1.0, 2.0, 3.0, 0.3, 0.2, 0.1));
    /// let e = g.inverse() * g;
    /// assert!((e.to_homogeneous() - Se3::identity().to_homogeneous()).amax() < 1e-15);
    /// ```
    pub fn inverse(&self) -> Self {
        let rotation = self.rotation.transpose();
        let translation = -(rotation * self.translation);
        Self::from_parts(rotation, translation)
    }

    /// The composition g h = (R_g R_h, R_g p_h + p_g): first `other`, then
    /// `self`, as a point map. The same as `self * other`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Se3;
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let g = Se3::from_parts(Matrix3::identity(), Vector3::x());
    /// let h = Se3::from_parts(Matrix3::identity(), Vector3::y());
    /// assert_eq!(g.compose(&h).translation, Vector3::new(1.0, 1.0, 0.0));
    /// assert_eq!(g.compose(&h), g * h);
    /// ```
    #[inline]
    pub fn compose(&self, other: &Self) -> Self {
        Self::from_parts(
            self.rotation * other.rotation,
            self.rotation * other.translation + self.translation,
        )
    }

    /// The image R x + p of the point x.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Se3;
    /// use screwgen::nalgebra::{Matrix3, Point3, Vector3};
    ///
    /// let g = Se3::from_parts(Matrix3::identity(), Vector3::x());
    /// assert_eq!(g.transform_point(&Point3::new(0.0, 1.0, 0.0)), Point3::new(1.0, 1.0, 0.0));
    /// ```
    #[inline]
    pub fn transform_point(&self, point: &Point3<T>) -> Point3<T> {
        Point3::from(self.rotation * point.coords + self.translation)
    }

    /// The image R v of the free vector v (translation does not act on it).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{so3_exp, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let quarter_turn = so3_exp(&Vector3::new(0.0, 0.0, core::f64::consts::FRAC_PI_2));
    /// let g = Se3::from_parts(quarter_turn, Vector3::new(5.0, 5.0, 5.0));
    /// assert!((g.transform_vector(&Vector3::x()) - Vector3::y()).norm() < 1e-15);
    /// ```
    #[inline]
    pub fn transform_vector(&self, vector: &Vector3<T>) -> Vector3<T> {
        self.rotation * vector
    }
}

fn check_finite<T: Real>(value: T, row: usize, column: usize) -> Result<(), PoseError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(PoseError::NotFinite {
            row,
            column,
            value: to_f64(value),
        })
    }
}

impl<T: Real> Mul<Se3<T>> for Se3<T> {
    type Output = Se3<T>;

    /// [`Se3::compose`].
    #[inline]
    fn mul(self, rhs: Se3<T>) -> Se3<T> {
        self.compose(&rhs)
    }
}

impl<T: Real> Mul<&Se3<T>> for Se3<T> {
    type Output = Se3<T>;

    /// [`Se3::compose`].
    #[inline]
    fn mul(self, rhs: &Se3<T>) -> Se3<T> {
        self.compose(rhs)
    }
}

impl<T: Real> Mul<Se3<T>> for &Se3<T> {
    type Output = Se3<T>;

    /// [`Se3::compose`].
    #[inline]
    fn mul(self, rhs: Se3<T>) -> Se3<T> {
        self.compose(&rhs)
    }
}

impl<T: Real> Mul<&Se3<T>> for &Se3<T> {
    type Output = Se3<T>;

    /// [`Se3::compose`].
    #[inline]
    fn mul(self, rhs: &Se3<T>) -> Se3<T> {
        self.compose(rhs)
    }
}

impl<T: Real> From<Isometry3<T>> for Se3<T> {
    /// The pose of an nalgebra isometry: R from its unit quaternion, p its
    /// translation.
    fn from(isometry: Isometry3<T>) -> Self {
        Self::from_parts(
            isometry.rotation.to_rotation_matrix().into_inner(),
            isometry.translation.vector,
        )
    }
}

impl<T: Real> From<Se3<T>> for Isometry3<T> {
    /// The nalgebra isometry of a pose (R as a unit quaternion).
    fn from(pose: Se3<T>) -> Self {
        let rotation = Rotation3::from_matrix_unchecked(pose.rotation);
        Isometry3::from_parts(
            Translation3::from(pose.translation),
            UnitQuaternion::from_rotation_matrix(&rotation),
        )
    }
}

impl<T: Real> approx::AbsDiffEq for Se3<T> {
    type Epsilon = T;

    fn default_epsilon() -> T {
        T::default_epsilon()
    }

    /// Entrywise on R and p.
    fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
        self.rotation.abs_diff_eq(&other.rotation, epsilon)
            && self.translation.abs_diff_eq(&other.translation, epsilon)
    }
}

impl<T: Real> approx::RelativeEq for Se3<T> {
    fn default_max_relative() -> T {
        T::default_max_relative()
    }

    /// Entrywise on R and p.
    fn relative_eq(&self, other: &Self, epsilon: T, max_relative: T) -> bool {
        self.rotation
            .relative_eq(&other.rotation, epsilon, max_relative)
            && self
                .translation
                .relative_eq(&other.translation, epsilon, max_relative)
    }
}

impl<T: Real> approx::UlpsEq for Se3<T> {
    fn default_max_ulps() -> u32 {
        T::default_max_ulps()
    }

    /// Entrywise on R and p.
    fn ulps_eq(&self, other: &Self, epsilon: T, max_ulps: u32) -> bool {
        self.rotation.ulps_eq(&other.rotation, epsilon, max_ulps)
            && self
                .translation
                .ulps_eq(&other.translation, epsilon, max_ulps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::twist::se3_hat;
    use crate::test_util::{expm4, random_unit, Rng};
    use approx::assert_relative_eq;
    use core::f64::consts::PI;

    fn homogeneous_inverse(g: &Se3<f64>) -> Matrix4<f64> {
        g.to_homogeneous().try_inverse().unwrap()
    }

    #[test]
    fn exp_matches_matrix_exponential_series() {
        let mut rng = Rng::new(40);
        let angles = [
            0.0,
            1e-9,
            1e-4,
            0.05,
            0.0999,
            0.1001,
            0.5,
            1.0,
            2.0,
            3.0,
            PI - 1e-3,
            5.0,
        ];
        for _ in 0..5 {
            for &angle in &angles {
                let omega = random_unit(&mut rng) * angle;
                let v = rng.vector3(2.0);
                let xi = from_parts(&v, &omega);
                let expected = expm4(&se3_hat(&xi));
                let error = (Se3::exp(&xi).to_homogeneous() - expected).amax();
                assert!(error < 1e-13, "angle {angle}: error {error}");
            }
        }
    }

    #[test]
    fn exp_of_pure_translation_is_exact() {
        let xi = Twist::new(1.5, -2.0, 0.25, 0.0, 0.0, 0.0);
        let g = Se3::exp(&xi);
        assert_eq!(g.rotation, Matrix3::identity());
        assert_eq!(g.translation, Vector3::new(1.5, -2.0, 0.25));
        assert_eq!(g.log(), xi);
    }

    #[test]
    fn log_inverts_exp() {
        let mut rng = Rng::new(41);
        let angles = [
            0.0,
            1e-12,
            1e-6,
            0.05,
            0.0999,
            0.1001,
            1.0,
            2.0,
            3.0,
            PI - 1e-4,
            PI - 1e-6,
        ];
        for _ in 0..10 {
            for &angle in &angles {
                let xi = from_parts(&rng.vector3(2.0), &(random_unit(&mut rng) * angle));
                let back = Se3::exp(&xi).log();
                // Near π the axis is sensitive as 1/(π − θ).
                let tol = 1e-12 + 1e-14 / (PI - angle);
                assert!(
                    (back - xi).norm() < tol,
                    "angle {angle}: {back:?} vs {xi:?}"
                );
            }
        }
    }

    #[test]
    fn exp_inverts_log_including_half_turns() {
        let mut rng = Rng::new(42);
        for _ in 0..50 {
            let g = rng.pose();
            assert_relative_eq!(Se3::exp(&g.log()), g, epsilon = 1e-12);
        }
        // Exactly half a turn about several axes, with a translation.
        for axis in [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            random_unit(&mut rng),
        ] {
            let rotation =
                UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(axis), PI)
                    .to_rotation_matrix()
                    .into_inner();
            let g = Se3::from_parts(rotation, rng.vector3(2.0));
            let xi = g.log();
            assert!((angular(&xi).norm() - PI).abs() < 1e-12);
            assert_relative_eq!(Se3::exp(&xi), g, epsilon = 1e-12);
        }
    }

    #[test]
    fn f32_exp_and_log() {
        let xi = Twist::new(0.1f32, -0.4, 0.3, 0.5, 1.0, -2.0);
        assert!((Se3::exp(&xi).log() - xi).norm() < 1e-5);
        let small = Twist::new(1.0f32, 0.0, 0.0, 0.0, 1e-4, 0.0);
        assert!((Se3::exp(&small).log() - small).norm() < 1e-6);
        let expected = expm4(&se3_hat(&xi.cast::<f64>()));
        assert!((Se3::exp(&xi).to_homogeneous().cast::<f64>() - expected).amax() < 1e-6);
    }

    #[test]
    #[allow(clippy::op_ref)] // The `Mul` impls for references are under test.
    fn inverse_and_composition_are_matrix_operations() {
        let mut rng = Rng::new(43);
        for _ in 0..20 {
            let g = rng.pose();
            let h = rng.pose();
            assert!((g.inverse().to_homogeneous() - homogeneous_inverse(&g)).amax() < 1e-13);
            let product = g.to_homogeneous() * h.to_homogeneous();
            assert!((g.compose(&h).to_homogeneous() - product).amax() < 1e-13);
            assert_eq!(g * h, g.compose(&h));
            assert_eq!(&g * h, g.compose(&h));
            assert_eq!(g * &h, g.compose(&h));
            assert_eq!(&g * &h, g.compose(&h));
        }
    }

    #[test]
    fn transforms_points_and_vectors_homogeneously() {
        let mut rng = Rng::new(44);
        for _ in 0..20 {
            let g = rng.pose();
            let x = rng.vector3(3.0);
            let m = g.to_homogeneous();
            let point = m * x.push(1.0);
            let vector = m * x.push(0.0);
            assert!((g.transform_point(&Point3::from(x)).coords - point.xyz()).norm() < 1e-14);
            assert!((g.transform_vector(&x) - vector.xyz()).norm() < 1e-14);
        }
    }

    #[test]
    fn from_homogeneous_accepts_poses() {
        let mut rng = Rng::new(45);
        for _ in 0..20 {
            let g = rng.pose();
            assert_eq!(Se3::from_homogeneous(&g.to_homogeneous()), Ok(g));
        }
    }

    #[test]
    fn from_homogeneous_rejects_non_poses() {
        let mut m = Matrix4::<f64>::identity();
        m[(1, 2)] = f64::NAN;
        assert!(matches!(
            Se3::from_homogeneous(&m),
            Err(PoseError::NotFinite {
                row: 1,
                column: 2,
                ..
            })
        ));
        let mut m = Matrix4::<f64>::identity();
        m[(2, 3)] = f64::INFINITY;
        assert_eq!(
            Se3::from_homogeneous(&m),
            Err(PoseError::NotFinite {
                row: 2,
                column: 3,
                value: f64::INFINITY
            })
        );
        let mut m = Matrix4::<f64>::identity();
        m[(3, 0)] = 0.5;
        assert_eq!(
            Se3::from_homogeneous(&m),
            Err(PoseError::BottomRow {
                found: [0.5, 0.0, 0.0, 1.0]
            })
        );
        let m = Matrix4::identity() * 2.0;
        assert_eq!(
            Se3::from_homogeneous(&m),
            Err(PoseError::BottomRow {
                found: [0.0, 0.0, 0.0, 2.0]
            })
        );
        assert!(matches!(
            Se3::from_homogeneous(&Matrix4::new_scaling(2.0)),
            Err(PoseError::NotOrthonormal { .. })
        ));
        let m = Matrix4::new_nonuniform_scaling(&Vector3::new(1.0, 1.0, 1.0 + 1e-6));
        assert!(matches!(
            Se3::from_homogeneous(&m),
            Err(PoseError::NotOrthonormal { tolerance, .. }) if tolerance == 1e-9
        ));
        let m = Matrix4::new_nonuniform_scaling(&Vector3::new(-1.0, 1.0, 1.0));
        assert_eq!(
            Se3::from_homogeneous(&m),
            Err(PoseError::Reflection { determinant: -1.0 })
        );
        // Overflow in RᵀR (inf − inf = NaN) is still rejected.
        let mut m = Matrix4::<f64>::identity();
        m[(0, 0)] = 1e200;
        m[(1, 0)] = -1e200;
        m[(0, 1)] = 1e200;
        assert!(matches!(
            Se3::from_homogeneous(&m),
            Err(PoseError::NotOrthonormal { .. })
        ));
        // Within tolerance is accepted as given.
        let m = Matrix4::new_nonuniform_scaling(&Vector3::new(1.0, 1.0, 1.0 + 1e-10));
        assert_eq!(
            Se3::from_homogeneous(&m).unwrap().rotation[(2, 2)],
            1.0 + 1e-10
        );
        // f32 has its own tolerance.
        let m = Matrix4::new_nonuniform_scaling(&Vector3::new(1.0f32, 1.0, 1.0 + 1e-6));
        assert!(Se3::from_homogeneous(&m).is_ok());
    }

    #[test]
    fn isometry_round_trip() {
        let mut rng = Rng::new(46);
        for _ in 0..20 {
            let g = rng.pose();
            let isometry = Isometry3::from(g);
            assert!((isometry.to_homogeneous() - g.to_homogeneous()).amax() < 1e-14);
            assert_relative_eq!(Se3::from(isometry), g, epsilon = 1e-14);
            let x = Point3::from(rng.vector3(1.0));
            assert!((isometry.transform_point(&x) - g.transform_point(&x)).norm() < 1e-14);
        }
    }

    #[test]
    fn approx_comparisons() {
        use approx::{AbsDiffEq, RelativeEq, UlpsEq};
        let g = Se3::<f64>::identity();
        let mut h = g;
        h.translation.x = 1e-10;
        assert!(g.abs_diff_eq(&h, 1e-9) && !g.abs_diff_eq(&h, 1e-11));
        assert!(g.relative_eq(&h, 1e-9, 1e-9));
        assert!(!g.ulps_eq(&h, Se3::<f64>::default_epsilon(), 4));
        assert!(g.ulps_eq(
            &g,
            Se3::<f64>::default_epsilon(),
            Se3::<f64>::default_max_ulps()
        ));
        let mut k = g;
        k.rotation[(0, 1)] = 1e-6;
        assert!(!g.abs_diff_eq(&k, 1e-9));
    }
}
