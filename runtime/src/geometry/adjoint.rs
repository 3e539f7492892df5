//! The adjoint action of SE(3) on twists, and its dual on wrenches.

use nalgebra::Matrix6;

use crate::geometry::se3::Se3;
use crate::geometry::so3::so3_hat;
use crate::geometry::twist::{angular, from_parts, linear, Twist, Wrench};
use crate::scalar::real::Real;

impl<T: Real> Se3<T> {
    /// The adjoint Ad_g, a 6 x 6 matrix on twists [v; ω]:
    ///
    /// ```text
    /// Ad_g = [ R   p^ R ]
    ///        [ 0    R   ]
    /// ```
    ///
    /// It changes the frame of a twist, (Ad_g ξ)^ = g ξ^ g⁻¹: for g = g_ab,
    /// a twist written in frame b becomes the same motion written in frame a
    /// (for example J^s = Ad_{g_e} J^b). Prefer [`Se3::adjoint_apply`] for a
    /// single twist.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Twist};
    ///
    /// let g = Se3::exp(&Twist::new(1.0, 0.5, 0.0, 0.2, 0.1, 0.3));
    /// let xi = Twist::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0);
    /// assert!((g.adjoint() * xi - g.adjoint_apply(&xi)).norm() < 1e-15);
    /// ```
    pub fn adjoint(&self) -> Matrix6<T> {
        let mut matrix = Matrix6::zeros();
        matrix
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&self.rotation);
        matrix
            .fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(so3_hat(&self.translation) * self.rotation));
        matrix
            .fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&self.rotation);
        matrix
    }

    /// The inverse adjoint Ad_g⁻¹ = Ad_{g⁻¹}, a 6 x 6 matrix on twists
    /// [v; ω]:
    ///
    /// ```text
    /// Ad_g⁻¹ = [ Rᵀ  −Rᵀ p^ ]
    ///          [ 0     Rᵀ   ]
    /// ```
    ///
    /// For g = g_ab it writes a twist given in frame a in frame b (for
    /// example J^b = Ad_{g_e}⁻¹ J^s). Prefer [`Se3::inverse_adjoint_apply`]
    /// for a single twist.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Twist};
    /// use screwgen::nalgebra::Matrix6;
    ///
    /// let g = Se3::exp(&Twist::new(1.0, 0.5, 0.0, 0.2, 0.1, 0.3));
    /// assert!((g.inverse_adjoint() * g.adjoint() - Matrix6::identity()).amax() < 1e-15);
    /// ```
    pub fn inverse_adjoint(&self) -> Matrix6<T> {
        let transposed = self.rotation.transpose();
        let mut matrix = Matrix6::zeros();
        matrix.fixed_view_mut::<3, 3>(0, 0).copy_from(&transposed);
        matrix
            .fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-(transposed * so3_hat(&self.translation))));
        matrix.fixed_view_mut::<3, 3>(3, 3).copy_from(&transposed);
        matrix
    }

    /// Ad_g ξ = [R v + p × (R ω); R ω], without forming the 6 x 6 matrix.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Twist};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // Frame b sits at (1, 0, 0) in frame a. The rotation about b's z axis,
    /// // written in frame a, is the rotation about z through (1, 0, 0).
    /// let g = Se3::from_parts(Matrix3::identity(), Vector3::x());
    /// let xi = Twist::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    /// assert_eq!(g.adjoint_apply(&xi), Twist::new(0.0, -1.0, 0.0, 0.0, 0.0, 1.0));
    /// ```
    #[inline]
    pub fn adjoint_apply(&self, twist: &Twist<T>) -> Twist<T> {
        let omega = self.rotation * angular(twist);
        let v = self.rotation * linear(twist) + self.translation.cross(&omega);
        from_parts(&v, &omega)
    }

    /// Ad_g⁻¹ ξ = [Rᵀ (v − p × ω); Rᵀ ω], without forming the 6 x 6 matrix
    /// or g⁻¹.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Twist};
    ///
    /// let g = Se3::exp(&Twist::new(1.0, 0.5, 0.0, 0.2, 0.1, 0.3));
    /// let xi = Twist::new(0.3, 0.0, 1.0, 1.0, 0.0, 0.0);
    /// assert!((g.inverse_adjoint_apply(&g.adjoint_apply(&xi)) - xi).norm() < 1e-15);
    /// ```
    #[inline]
    pub fn inverse_adjoint_apply(&self, twist: &Twist<T>) -> Twist<T> {
        let omega = angular(twist);
        let v = self
            .rotation
            .tr_mul(&(linear(twist) - self.translation.cross(&omega)));
        from_parts(&v, &self.rotation.tr_mul(&omega))
    }

    /// The wrench F = [f; m] written in frame b, rewritten in frame a for
    /// g = g_ab: Ad_{g⁻¹}ᵀ F = [R f; p × (R f) + R m].
    ///
    /// The moment is taken about the new origin. It preserves power:
    /// (Ad_{g⁻¹}ᵀ F)ᵀ (Ad_g ξ) = Fᵀ ξ.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, Wrench};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A pure force along y applied at the tool, 2 m along x from the base:
    /// // about the base origin it has a moment 2 about z.
    /// let g = Se3::from_parts(Matrix3::identity(), Vector3::new(2.0, 0.0, 0.0));
    /// let f = Wrench::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0);
    /// assert_eq!(g.transform_wrench(&f), Wrench::new(0.0, 1.0, 0.0, 0.0, 0.0, 2.0));
    /// ```
    #[inline]
    pub fn transform_wrench(&self, wrench: &Wrench<T>) -> Wrench<T> {
        let force = self.rotation * linear(wrench);
        let moment = self.translation.cross(&force) + self.rotation * angular(wrench);
        from_parts(&force, &moment)
    }
}

#[cfg(test)]
mod tests {
    use crate::geometry::twist::se3_hat;
    use crate::test_util::Rng;

    #[test]
    fn adjoint_of_product_is_product_of_adjoints() {
        let mut rng = Rng::new(20);
        for _ in 0..20 {
            let g = rng.pose();
            let h = rng.pose();
            let error = ((g * h).adjoint() - g.adjoint() * h.adjoint()).amax();
            assert!(error < 1e-12, "{error}");
        }
    }

    #[test]
    fn adjoint_of_inverse_is_inverse_of_adjoint() {
        let mut rng = Rng::new(21);
        for _ in 0..20 {
            let g = rng.pose();
            // Inverted numerically (LU), not by the formula.
            let inverse = g.adjoint().try_inverse().unwrap();
            assert!((g.inverse().adjoint() - inverse).amax() < 1e-12);
            assert!((g.inverse_adjoint() - inverse).amax() < 1e-12);
        }
    }

    #[test]
    fn adjoint_conjugates_the_hat() {
        let mut rng = Rng::new(22);
        for _ in 0..20 {
            let g = rng.pose();
            let xi = rng.twist(2.0);
            let m = g.to_homogeneous();
            let conjugated = m * se3_hat(&xi) * m.try_inverse().unwrap();
            assert!((se3_hat(&(g.adjoint() * xi)) - conjugated).amax() < 1e-12);
            assert!((se3_hat(&g.adjoint_apply(&xi)) - conjugated).amax() < 1e-12);
            let back = m.try_inverse().unwrap() * se3_hat(&xi) * m;
            assert!((se3_hat(&g.inverse_adjoint_apply(&xi)) - back).amax() < 1e-12);
            assert!((se3_hat(&(g.inverse_adjoint() * xi)) - back).amax() < 1e-12);
        }
    }

    #[test]
    fn wrench_transform_preserves_power() {
        let mut rng = Rng::new(23);
        for _ in 0..20 {
            let g = rng.pose();
            let xi = rng.twist(2.0);
            let f = rng.twist(2.0);
            let power = f.dot(&xi);
            let moved = g.transform_wrench(&f).dot(&g.adjoint_apply(&xi));
            assert!((power - moved).abs() < 1e-12);
            // It is Ad_{g⁻¹}ᵀ.
            assert!((g.transform_wrench(&f) - g.inverse_adjoint().transpose() * f).norm() < 1e-12);
        }
    }
}
