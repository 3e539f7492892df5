//! The inertial of a rigid body: its mass, centre of mass and rotational
//! inertia, in the base frame at θ = 0.

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::geometry::se3::Se3;
use crate::geometry::so3::so3_hat;
use crate::scalar::real::Real;

/// The mass properties of the rigid body a joint moves, all in the base
/// frame at θ = 0 (the frame of the joint's ω and q):
///
/// - `mass` m (kg), m ≥ 0;
/// - `center_of_mass` c (m), the centre of mass;
/// - `inertia` I_c (kg·m²), the rotational inertia about the centre of mass,
///   symmetric positive semi-definite and obeying the triangle inequality
///   I_xx + I_yy ≥ I_zz (and its permutations, on its principal moments).
///
/// A body without `<inertial>` in its URDF, or a joint without mass keys, is
/// massless: [`Inertial::massless`] (all zeros), the default.
///
/// Its spatial inertia about the base origin, for twists [v; ω] and wrenches
/// [f; m] (linear parts first), is
///
/// ```text
/// G = [ m 1        −m ĉ           ]
///     [ m ĉ        I_c − m ĉ ĉ    ]
/// ```
///
/// so that the body's momentum is G ξ for a spatial twist ξ.
///
/// # Example
///
/// ```
/// use screwgen::Inertial;
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// // A 2 kg point mass at x = 0.5.
/// let body = Inertial::new(2.0_f64, Vector3::new(0.5, 0.0, 0.0), Matrix3::zeros());
/// let g = body.spatial_inertia();
/// // Its moment of inertia about the base z axis is m x² = 0.5.
/// assert!((g[(5, 5)] - 0.5).abs() < 1e-15);
/// assert_eq!(Inertial::<f64>::default(), Inertial::massless());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial<T: Real> {
    /// m, in kg.
    pub mass: T,
    /// c, the centre of mass, in the base frame at θ = 0.
    pub center_of_mass: Vector3<T>,
    /// I_c, the inertia about the centre of mass, base-frame axes, θ = 0.
    pub inertia: Matrix3<T>,
}

impl<T: Real> Inertial<T> {
    /// No mass: every entry zero (the default).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Inertial;
    ///
    /// assert_eq!(Inertial::<f64>::massless().mass, 0.0);
    /// ```
    pub fn massless() -> Self {
        Self {
            mass: T::zero(),
            center_of_mass: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }

    /// The body of `mass` m at `center_of_mass` c with `inertia` I_c about c
    /// (unchecked here; chains check it when they are built).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Inertial;
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let rod = Inertial::new(1.0, Vector3::new(0.0, 0.0, 0.25), Matrix3::from_diagonal(
    ///     &Vector3::new(1.0 / 48.0, 1.0 / 48.0, 0.0),
    /// ));
    /// assert_eq!(rod.mass, 1.0);
    /// ```
    pub fn new(mass: T, center_of_mass: Vector3<T>, inertia: Matrix3<T>) -> Self {
        Self {
            mass,
            center_of_mass,
            inertia,
        }
    }

    /// The 6 × 6 spatial inertia G about the base origin (base-frame axes,
    /// θ = 0), ordered [v; ω] × [f; m]; see the type's docs.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Inertial;
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let body = Inertial::new(3.0, Vector3::new(0.0, 0.2, 0.0), Matrix3::identity() * 0.01);
    /// let g = body.spatial_inertia();
    /// assert_eq!(g, g.transpose());
    /// assert_eq!(g[(0, 0)], 3.0);
    /// ```
    pub fn spatial_inertia(&self) -> Matrix6<T> {
        let hat = so3_hat(&self.center_of_mass);
        let first_moment = hat * self.mass;
        let rotational = self.inertia - first_moment * hat;
        let mut g = Matrix6::zeros();
        g.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        g.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-first_moment));
        g.fixed_view_mut::<3, 3>(3, 0).copy_from(&first_moment);
        g.fixed_view_mut::<3, 3>(3, 3).copy_from(&rotational);
        g
    }
}

impl<T: Real> Inertial<T> {
    /// The same body moved rigidly by `g` = (R, p): mass m, centre of mass
    /// R c + p, inertia R I_c Rᵀ. With g = P_j(θ), the joint's prefix
    /// product, it is the body at θ.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Inertial, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let rod = Inertial::new(1.0, Vector3::x(), Matrix3::from_diagonal(&Vector3::new(0.0, 1.0, 1.0)));
    /// // A quarter turn about z: the rod points along y.
    /// let quarter = Se3::from_parts(
    ///     Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0),
    ///     Vector3::zeros(),
    /// );
    /// let moved = rod.transformed(&quarter);
    /// assert_eq!(moved.center_of_mass, Vector3::y());
    /// assert_eq!(moved.inertia, Matrix3::from_diagonal(&Vector3::new(1.0, 0.0, 1.0)));
    /// ```
    pub fn transformed(&self, g: &Se3<T>) -> Self {
        Self {
            mass: self.mass,
            center_of_mass: g.rotation * self.center_of_mass + g.translation,
            inertia: g.rotation * self.inertia * g.rotation.transpose(),
        }
    }

    /// The principal moments of the inertia (the eigenvalues of its
    /// symmetric part), smallest first.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Inertial;
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let body = Inertial::new(1.0_f64, Vector3::zeros(), Matrix3::new(
    ///     2.0, 1.0, 0.0,
    ///     1.0, 2.0, 0.0,
    ///     0.0, 0.0, 2.0,
    /// ));
    /// let [a, b, c] = body.principal_moments();
    /// assert!((a - 1.0).abs() < 1e-12 && (b - 2.0).abs() < 1e-12 && (c - 3.0).abs() < 1e-12);
    /// ```
    pub fn principal_moments(&self) -> [T; 3] {
        let symmetric =
            (self.inertia + self.inertia.transpose()) * crate::scalar::real::constant::<T>(0.5);
        let values = symmetric.symmetric_eigenvalues();
        let mut moments = [values[0], values[1], values[2]];
        moments.sort_unstable_by(|a, b| a.partial_cmp(b).unwrap_or(core::cmp::Ordering::Equal));
        moments
    }
}

/// The ten inertial parameters of a body, in the order of the columns of
/// [`Regressor`](crate::Regressor):
///
/// ```text
/// π = [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]
/// ```
///
/// the mass, the first moment h = m c and the inertia I_O about the base
/// origin (base frame at θ = 0), I_O = I_c + m (|c|² 1 − c cᵀ). The body's
/// inverse dynamics is linear in them (its spatial inertia is
/// `[m 1, −ĥ; ĥ, I_O]`).
impl<T: Real> Inertial<T> {
    /// π of this body (see above): [m, m c, I_O by the lower triangle
    /// xx, xy, yy, xz, yz, zz].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Inertial;
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // 2 kg at x = 0.5: h = (1, 0, 0), I_O adds m x² = 0.5 to I_yy and I_zz.
    /// let body = Inertial::new(2.0_f64, Vector3::new(0.5, 0.0, 0.0), Matrix3::identity() * 0.1);
    /// let pi = body.to_parameters();
    /// assert_eq!(pi, [2.0, 1.0, 0.0, 0.0, 0.1, 0.0, 0.6, 0.0, 0.0, 0.6]);
    /// let back = Inertial::from_parameters(&pi);
    /// assert_eq!(back.center_of_mass, body.center_of_mass);
    /// assert!((back.inertia - body.inertia).norm() < 1e-15);
    /// ```
    pub fn to_parameters(&self) -> [T; 10] {
        let (m, c) = (self.mass, self.center_of_mass);
        let h = c * m;
        let about_origin =
            self.inertia + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
        let i = |r: usize, k: usize| {
            (about_origin[(r, k)] + about_origin[(k, r)]) * crate::scalar::real::constant::<T>(0.5)
        };
        [
            m,
            h.x,
            h.y,
            h.z,
            i(0, 0),
            i(0, 1),
            i(1, 1),
            i(0, 2),
            i(1, 2),
            i(2, 2),
        ]
    }

    /// The body of the parameters π (the inverse of
    /// [`to_parameters`](Self::to_parameters)): c = h / m and
    /// I_c = I_O − m (|c|² 1 − c cᵀ). Where m = 0, c = 0 and I_c = I_O (a
    /// first moment without mass is not a body: it is dropped). Unchecked
    /// here: identified parameters need not be physical, and the chains
    /// check an inertial when they are built.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Inertial;
    ///
    /// let body = Inertial::from_parameters(&[4.0_f64, 0.0, 0.0, 2.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    /// assert_eq!(body.center_of_mass.z, 0.5);
    /// // m z² = 1 of I_O's x and y moments is the offset.
    /// assert_eq!(body.inertia[(0, 0)], 0.0);
    /// ```
    pub fn from_parameters(parameters: &[T; 10]) -> Self {
        let [m, hx, hy, hz, xx, xy, yy, xz, yz, zz] = *parameters;
        let about_origin = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
        if m == T::zero() {
            return Self::new(m, Vector3::zeros(), about_origin);
        }
        let c = Vector3::new(hx, hy, hz) / m;
        let offset = (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
        Self::new(m, c, about_origin - offset)
    }
}

impl<T: Real> Default for Inertial<T> {
    fn default() -> Self {
        Self::massless()
    }
}
