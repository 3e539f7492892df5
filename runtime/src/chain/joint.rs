//! One-degree-of-freedom joints and their twists.

use nalgebra::{Matrix3, Vector3};

use crate::chain::error::ChainError;
use crate::geometry::inertia::Inertial;
use crate::geometry::se3::Se3;
use crate::geometry::so3::so3_hat;
use crate::geometry::twist::{from_parts, Twist};
use crate::scalar::real::{constant, is_double_precision, to_f64, tolerance, Real};

/// How a joint moves: the shape of its twist ξ = [v; ω].
///
/// # Example
///
/// ```
/// use screwgen::{Joint, JointKind};
/// use screwgen::nalgebra::Vector3;
///
/// let screw = Joint::helical(Vector3::z(), Vector3::zeros(), 0.01);
/// assert_eq!(screw.kind, JointKind::Helical { pitch: 0.01 });
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind<T> {
    /// Rotation by θ radians about the unit axis ω through the point q:
    /// ξ = [−ω × q; ω].
    Revolute,
    /// Translation by θ metres along the unit direction v: ξ = [v; 0].
    Prismatic,
    /// Rotation by θ about the unit axis ω through q together with a
    /// translation h θ along ω: ξ = [−ω × q + h ω; ω].
    Helical {
        /// The pitch h, metres per radian.
        pitch: T,
    },
}

/// A joint of a product-of-exponentials chain, given at the zero
/// configuration θ = 0 in the base frame.
///
/// `axis` is ω for a revolute or helical joint and the direction v for a
/// prismatic one; it must be a unit vector. `point` is a point q on the axis
/// of a revolute or helical joint (any point of the line gives the same
/// twist); a prismatic joint ignores it. `limits` are the lower and upper
/// bounds of θ (radians, or metres for a prismatic joint), if any; screwgen
/// carries them but does not clamp to them. `velocity_limit` bounds |θ̇|
/// (rad/s, or m/s) and `effort_limit` the joint's torque or force (N·m, or
/// N), as a URDF's `<limit velocity effort>`; `None` is unbounded. Nothing is checked here:
/// [`PoeChain::new`](crate::PoeChain::new) checks every joint.
///
/// With the `serde` feature a joint is the map
/// `{ "type": "revolute", "omega": [..], "q": [..] }`,
/// `{ "type": "prismatic", "v": [..] }` or
/// `{ "type": "helical", "omega": [..], "q": [..], "pitch": h }`, each with an
/// optional `"limits": [lower, upper]`, optional `"velocity_limit": v` and
/// `"effort_limit": e`, and, when reading, an optional
/// `"name"` that is not kept (see [`PoeChain`](crate::PoeChain)).
///
/// # Example
///
/// ```
/// use screwgen::{Joint, Twist};
/// use screwgen::nalgebra::Vector3;
///
/// let elbow = Joint::revolute(Vector3::z(), Vector3::new(0.5, 0.0, 0.0)).with_limits(-2.0, 2.0);
/// // ξ = [−ω × q; ω]
/// assert_eq!(elbow.twist(), Twist::new(0.0, -0.5, 0.0, 0.0, 0.0, 1.0));
/// assert_eq!(elbow.limits, Some([-2.0, 2.0]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint<T: Real> {
    /// How the joint moves.
    pub kind: JointKind<T>,
    /// ω (revolute, helical) or v (prismatic), a unit vector in the base frame.
    pub axis: Vector3<T>,
    /// q, a point on the axis in the base frame (revolute, helical); unused
    /// for a prismatic joint.
    pub point: Vector3<T>,
    /// `[lower, upper]` bounds of θ, if any.
    pub limits: Option<[T; 2]>,
    /// The largest |θ̇| (rad/s, or m/s for a prismatic joint), if bounded.
    pub velocity_limit: Option<T>,
    /// The largest |τ| (N·m, or N for a prismatic joint), if bounded.
    pub effort_limit: Option<T>,
    /// The rigid body the joint moves (every link fixed behind it, merged):
    /// mass, centre of mass and inertia in the base frame at θ = 0.
    /// Massless unless given ([`Joint::with_inertial`]).
    pub inertial: Inertial<T>,
    /// The reflected rotor inertia (kg·m², or kg for a prismatic joint)
    /// added to the mass matrix's diagonal entry of this joint; 0 unless
    /// given ([`Joint::with_armature`]).
    pub armature: T,
}

impl<T: Real> Joint<T> {
    /// A revolute joint: rotation about the unit `axis` ω through `point` q,
    /// ξ = [−ω × q; ω]. No limits.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Twist};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::x(), Vector3::new(0.0, 0.0, 1.0));
    /// assert_eq!(joint.twist(), Twist::new(0.0, 1.0, 0.0, 1.0, 0.0, 0.0));
    /// ```
    pub fn revolute(axis: Vector3<T>, point: Vector3<T>) -> Self {
        Self::of_kind(JointKind::Revolute, axis, point)
    }

    /// A prismatic joint: translation along the unit `direction` v,
    /// ξ = [v; 0]. Its `point` is zero; no limits.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Twist};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::y());
    /// assert_eq!(slide.twist(), Twist::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0));
    /// ```
    pub fn prismatic(direction: Vector3<T>) -> Self {
        Self::of_kind(JointKind::Prismatic, direction, Vector3::zeros())
    }

    /// A helical (screw) joint: rotation about the unit `axis` ω through
    /// `point` q with `pitch` h metres of travel along ω per radian,
    /// ξ = [−ω × q + h ω; ω]. No limits.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Twist};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let screw = Joint::helical(Vector3::z(), Vector3::zeros(), 0.002);
    /// assert_eq!(screw.twist(), Twist::new(0.0, 0.0, 0.002, 0.0, 0.0, 1.0));
    /// ```
    pub fn helical(axis: Vector3<T>, point: Vector3<T>, pitch: T) -> Self {
        Self::of_kind(JointKind::Helical { pitch }, axis, point)
    }

    /// A joint of `kind` about or along `axis` through `point`, without
    /// limits, body or armature.
    fn of_kind(kind: JointKind<T>, axis: Vector3<T>, point: Vector3<T>) -> Self {
        Self {
            kind,
            axis,
            point,
            limits: None,
            velocity_limit: None,
            effort_limit: None,
            inertial: Inertial::massless(),
            armature: T::zero(),
        }
    }

    /// The same joint with limits `lower` ≤ θ ≤ `upper`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Joint;
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::prismatic(Vector3::z()).with_limits(0.0, 0.3);
    /// assert_eq!(joint.limits, Some([0.0, 0.3]));
    /// ```
    pub fn with_limits(mut self, lower: T, upper: T) -> Self {
        self.limits = Some([lower, upper]);
        self
    }

    /// The same joint with |θ̇| ≤ `limit` (rad/s, or m/s for a prismatic
    /// joint), a URDF's `<limit velocity>`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Joint;
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::z(), Vector3::zeros()).with_velocity_limit(3.15);
    /// assert_eq!(joint.velocity_limit, Some(3.15));
    /// ```
    pub fn with_velocity_limit(mut self, limit: T) -> Self {
        self.velocity_limit = Some(limit);
        self
    }

    /// The same joint with |τ| ≤ `limit` (N·m, or N for a prismatic joint),
    /// a URDF's `<limit effort>`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Joint;
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::prismatic(Vector3::z()).with_effort_limit(200.0);
    /// assert_eq!(joint.effort_limit, Some(200.0));
    /// ```
    pub fn with_effort_limit(mut self, limit: T) -> Self {
        self.effort_limit = Some(limit);
        self
    }

    /// The same joint moving the rigid body `inertial` (mass, centre of
    /// mass and inertia about it, in the base frame at θ = 0).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Inertial, Joint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let body = Inertial::new(1.5, Vector3::new(0.2, 0.0, 0.0), Matrix3::identity() * 1e-3);
    /// let joint = Joint::revolute(Vector3::z(), Vector3::zeros()).with_inertial(body);
    /// assert_eq!(joint.inertial.mass, 1.5);
    /// ```
    pub fn with_inertial(mut self, inertial: Inertial<T>) -> Self {
        self.inertial = inertial;
        self
    }

    /// The same joint with reflected rotor inertia `armature` (kg·m², or kg
    /// for a prismatic joint), added to M(θ)'s diagonal entry of the joint.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Joint;
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::z(), Vector3::zeros()).with_armature(0.1);
    /// assert_eq!(joint.armature, 0.1);
    /// ```
    pub fn with_armature(mut self, armature: T) -> Self {
        self.armature = armature;
        self
    }

    /// The joint's twist ξ = [v; ω] at the zero configuration, in the base
    /// frame: [−ω × q; ω], [v; 0] or [−ω × q + h ω; ω].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Twist};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::z(), Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(joint.twist(), Twist::new(0.0, -1.0, 0.0, 0.0, 0.0, 1.0));
    /// ```
    pub fn twist(&self) -> Twist<T> {
        match self.kind {
            JointKind::Revolute => from_parts(&-self.axis.cross(&self.point), &self.axis),
            JointKind::Prismatic => from_parts(&self.axis, &Vector3::zeros()),
            JointKind::Helical { pitch } => from_parts(
                &(self.axis * pitch - self.axis.cross(&self.point)),
                &self.axis,
            ),
        }
    }

    /// The joint's motion exp(ξ θ), in closed form for a unit axis:
    /// R = I + sin θ ω^ + (1 − cos θ) ω^² and p = (I − R) q (+ h θ ω for a
    /// helical joint); (I, θ v) for a prismatic joint.
    ///
    /// Equal to `Se3::exp(&(joint.twist() * theta))` when the axis is a unit
    /// vector, with one `sin_cos` and no square root.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Joint;
    /// use screwgen::nalgebra::{Point3, Vector3};
    ///
    /// // Half a turn about z through (1, 0, 0) takes the origin to (2, 0, 0).
    /// let joint = Joint::revolute(Vector3::z(), Vector3::new(1.0, 0.0, 0.0));
    /// let g = joint.exp(core::f64::consts::PI);
    /// let moved = g.transform_point(&Point3::origin());
    /// assert!((moved - Point3::new(2.0, 0.0, 0.0)).norm() < 1e-15);
    /// ```
    pub fn exp(&self, theta: T) -> Se3<T> {
        let pitch = match self.kind {
            JointKind::Prismatic => {
                return Se3::from_parts(Matrix3::identity(), self.axis * theta);
            }
            JointKind::Revolute => None,
            JointKind::Helical { pitch } => Some(pitch),
        };
        let (sin, cos) = theta.sin_cos_of();
        let hat = so3_hat(&self.axis);
        let rotation = Matrix3::identity() + hat * sin + hat * hat * (T::one() - cos);
        let mut translation = self.point - rotation * self.point;
        if let Some(pitch) = pitch {
            translation += self.axis * (pitch * theta);
        }
        Se3::from_parts(rotation, translation)
    }

    /// Whether θ is within the joint's limits (`lower ≤ θ ≤ upper`); for a
    /// joint without limits, whether θ is finite.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Joint;
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(-1.0, 1.0);
    /// assert!(joint.within_limits(0.5));
    /// assert!(!joint.within_limits(1.5));
    /// ```
    pub fn within_limits(&self, theta: T) -> bool {
        match self.limits {
            Some([lower, upper]) => lower <= theta && theta <= upper,
            None => theta.is_finite(),
        }
    }

    /// The key of `axis` in a chain description: `omega`, or `v` for a
    /// prismatic joint.
    pub(crate) fn axis_key(&self) -> &'static str {
        match self.kind {
            JointKind::Prismatic => "v",
            JointKind::Revolute | JointKind::Helical { .. } => "omega",
        }
    }

    /// Checks the joint at `index` of a chain: finite values, a unit axis,
    /// ordered limits, positive velocity and effort limits.
    pub(crate) fn check(&self, index: usize) -> Result<(), ChainError> {
        let not_finite = |key: &'static str, value: T| ChainError::NotFinite {
            index,
            key,
            value: to_f64(value),
        };
        let axis_key = self.axis_key();
        if let Some(&value) = self.axis.iter().find(|value| !value.is_finite()) {
            return Err(not_finite(axis_key, value));
        }
        if !matches!(self.kind, JointKind::Prismatic) {
            if let Some(&value) = self.point.iter().find(|value| !value.is_finite()) {
                return Err(not_finite("q", value));
            }
        }
        if let JointKind::Helical { pitch } = self.kind {
            if !pitch.is_finite() {
                return Err(not_finite("pitch", pitch));
            }
        }
        if let Some([lower, upper]) = self.limits {
            for value in [lower, upper] {
                if !value.is_finite() {
                    return Err(not_finite("limits", value));
                }
            }
            if lower > upper {
                return Err(ChainError::InvalidLimits {
                    index,
                    lower: to_f64(lower),
                    upper: to_f64(upper),
                });
            }
        }
        for (key, limit) in [
            ("velocity_limit", self.velocity_limit),
            ("effort_limit", self.effort_limit),
        ] {
            match limit {
                Some(value) if value.partial_cmp(&T::zero()).is_none() => {
                    return Err(not_finite(key, value))
                }
                // +∞ is a bound that never binds: unbounded, written out.
                Some(value) if value <= T::zero() => {
                    return Err(ChainError::NonPositiveLimit {
                        index,
                        key,
                        value: to_f64(value),
                    })
                }
                _ => {}
            }
        }
        let norm = self.axis.norm();
        let tolerance = tolerance::<T>();
        if !norm.is_finite() || (norm - T::one()).abs() > tolerance {
            return Err(ChainError::NotUnit {
                index,
                key: axis_key,
                norm: to_f64(norm),
                tolerance: to_f64(tolerance),
            });
        }
        self.check_body(index)
    }

    /// The checks of the joint's body and armature: finite, mass ≥ 0,
    /// armature ≥ 0, an inertia some rigid body has (the rules of
    /// `screwgen_urdf::rules::inertia_problem`).
    fn check_body(&self, index: usize) -> Result<(), ChainError> {
        let not_finite = |key: &'static str, value: T| ChainError::NotFinite {
            index,
            key,
            value: to_f64(value),
        };
        let body = &self.inertial;
        let values = [
            ("mass", core::slice::from_ref(&body.mass)),
            ("com", body.center_of_mass.as_slice()),
            ("inertia", body.inertia.as_slice()),
            ("armature", core::slice::from_ref(&self.armature)),
        ];
        for (key, values) in values {
            if let Some(&value) = values.iter().find(|value| !value.is_finite()) {
                return Err(not_finite(key, value));
            }
        }
        if body.mass < T::zero() {
            return Err(ChainError::NegativeMass {
                index,
                mass: to_f64(body.mass),
            });
        }
        if self.armature < T::zero() {
            return Err(ChainError::NegativeArmature {
                index,
                armature: to_f64(self.armature),
            });
        }
        if let Some(reason) = inertia_problem(body) {
            return Err(ChainError::InvalidInertia {
                index,
                reason,
                principal_moments: body.principal_moments().map(to_f64),
            });
        }
        Ok(())
    }
}

/// What is wrong with a body's (finite) inertia, if anything: the rules of
/// `screwgen_urdf::rules::inertia_problem`, with its relative tolerance
/// (1e-6 of the trace; 1e-5 for `f32`).
fn inertia_problem<T: Real>(body: &Inertial<T>) -> Option<&'static str> {
    let relative: T = if is_double_precision::<T>() {
        constant(1e-6)
    } else {
        constant(1e-5)
    };
    let inertia = &body.inertia;
    let largest = inertia.amax();
    let asymmetry = (inertia - inertia.transpose()).amax();
    if asymmetry > relative * largest {
        return Some("is not symmetric");
    }
    if body.mass == T::zero() && largest > T::zero() {
        return Some("is not zero on a massless body");
    }
    let [i1, i2, i3] = body.principal_moments();
    let scale = relative * (i1.abs() + i2.abs() + i3.abs());
    if i1 < -scale {
        return Some("is not positive semi-definite");
    }
    if i1 + i2 < i3 - scale {
        return Some("breaks the triangle inequality");
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::twist::se3_hat;
    use crate::test_util::{expm4, random_unit, Rng};

    fn joints(rng: &mut Rng) -> [Joint<f64>; 3] {
        [
            Joint::revolute(random_unit(rng), rng.vector3(2.0)),
            Joint::prismatic(random_unit(rng)),
            Joint::helical(random_unit(rng), rng.vector3(2.0), rng.uniform(-0.5, 0.5)),
        ]
    }

    #[test]
    fn twists_follow_the_notes_convention() {
        let omega = Vector3::new(0.0, 0.0, 1.0);
        let q = Vector3::new(0.0, 0.0, 2.0);
        // The lecture notes' ξ_1 = [−ω × q; ω] with q on the axis: no linear part.
        assert_eq!(
            Joint::revolute(omega, q).twist(),
            Twist::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
        );
        // Errata 3: ω_2 = [−1, 0, 0], q_2 = [0, 0, l0] gives [0, −l0, 0, −1, 0, 0].
        let l0 = 0.7;
        let xi2 = Joint::revolute(-Vector3::x(), Vector3::new(0.0, 0.0, l0)).twist();
        assert_eq!(xi2, Twist::new(0.0, -l0, 0.0, -1.0, 0.0, 0.0));
        // ξ_5 = [0, −l0, l1, −1, 0, 0] with q_5 = [0, l1, l0].
        let l1 = 0.4;
        let xi5 = Joint::revolute(-Vector3::x(), Vector3::new(0.0, l1, l0)).twist();
        assert_eq!(xi5, Twist::new(0.0, -l0, l1, -1.0, 0.0, 0.0));
        let xi3 = Joint::prismatic(Vector3::y()).twist();
        assert_eq!(xi3, Twist::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0));
        let helix = Joint::helical(Vector3::y(), Vector3::new(1.0, 0.0, 0.0), 0.25).twist();
        // −ω × q = −(ŷ × x̂) = ẑ, plus h ω.
        assert_eq!(helix, Twist::new(0.0, 0.25, 1.0, 0.0, 1.0, 0.0));
    }

    #[test]
    fn exp_matches_matrix_exponential_series() {
        let mut rng = Rng::new(30);
        for _ in 0..10 {
            for joint in joints(&mut rng) {
                let theta = rng.uniform(-3.0, 3.0);
                let expected = expm4(&(se3_hat(&joint.twist()) * theta));
                let error = (joint.exp(theta).to_homogeneous() - expected).amax();
                assert!(error < 1e-12, "{joint:?} at {theta}: {error}");
            }
        }
    }

    #[test]
    fn exp_at_zero_is_identity() {
        let mut rng = Rng::new(31);
        for joint in joints(&mut rng) {
            let g = joint.exp(0.0);
            assert_eq!(g.rotation, Matrix3::identity());
            assert!(g.translation.norm() < 1e-15);
        }
    }

    #[test]
    fn helical_point_moves_along_and_around_the_axis() {
        let joint = Joint::helical(Vector3::z(), Vector3::new(1.0, 0.0, 0.0), 0.1);
        let g = joint.exp(core::f64::consts::FRAC_PI_2);
        // The origin, 1 from the axis, turns a quarter about it and rises h θ.
        let expected = Vector3::new(1.0, -1.0, 0.1 * core::f64::consts::FRAC_PI_2);
        assert!((g.translation - expected).norm() < 1e-15);
    }

    #[test]
    fn limits() {
        let joint = Joint::revolute(Vector3::z(), Vector3::zeros());
        assert!(joint.within_limits(1e9));
        assert!(!joint.within_limits(f64::NAN) && !joint.within_limits(f64::INFINITY));
        let joint = joint.with_limits(-1.0, 2.0);
        assert!(joint.within_limits(-1.0) && joint.within_limits(2.0));
        assert!(!joint.within_limits(-1.01) && !joint.within_limits(f64::NAN));
    }

    #[test]
    fn check_names_the_wrong_value() {
        let ok = Joint::revolute(Vector3::z(), Vector3::zeros());
        assert_eq!(ok.check(0), Ok(()));
        let long = Joint::prismatic(Vector3::new(0.0, 3.0, 4.0));
        assert_eq!(
            long.check(4),
            Err(ChainError::NotUnit {
                index: 4,
                key: "v",
                norm: 5.0,
                tolerance: 1e-9
            })
        );
        let nan_point = Joint::revolute(Vector3::z(), Vector3::new(0.0, f64::NAN, 0.0));
        assert!(matches!(
            nan_point.check(1),
            Err(ChainError::NotFinite {
                index: 1,
                key: "q",
                ..
            })
        ));
        let inf_axis = Joint::helical(Vector3::new(f64::INFINITY, 0.0, 0.0), Vector3::zeros(), 0.0);
        assert_eq!(
            inf_axis.check(2),
            Err(ChainError::NotFinite {
                index: 2,
                key: "omega",
                value: f64::INFINITY
            })
        );
        let bad_pitch = Joint::helical(Vector3::z(), Vector3::zeros(), f64::NAN);
        assert!(matches!(
            bad_pitch.check(0),
            Err(ChainError::NotFinite { key: "pitch", .. })
        ));
        let reversed = ok.with_limits(1.0, -1.0);
        assert_eq!(
            reversed.check(3),
            Err(ChainError::InvalidLimits {
                index: 3,
                lower: 1.0,
                upper: -1.0
            })
        );
        let infinite = ok.with_limits(f64::NEG_INFINITY, 1.0);
        assert!(matches!(
            infinite.check(0),
            Err(ChainError::NotFinite { key: "limits", .. })
        ));
        // A prismatic joint ignores its point.
        let mut slide = Joint::prismatic(Vector3::x());
        slide.point = Vector3::repeat(f64::NAN);
        assert_eq!(slide.check(0), Ok(()));
    }

    #[test]
    fn unit_tolerance_depends_on_precision() {
        let nearly = |e: f64| Vector3::new(0.0, 0.0, 1.0 + e);
        assert!(Joint::revolute(nearly(5e-10), Vector3::zeros())
            .check(0)
            .is_ok());
        assert!(Joint::revolute(nearly(5e-9), Vector3::zeros())
            .check(0)
            .is_err());
        let nearly32 = |e: f32| Vector3::new(0.0, 0.0, 1.0 + e);
        assert!(Joint::revolute(nearly32(5e-6), Vector3::zeros())
            .check(0)
            .is_ok());
        assert!(Joint::revolute(nearly32(5e-5), Vector3::zeros())
            .check(0)
            .is_err());
        // f32 axes written with 7 digits pass.
        let written = Vector3::new(0.577_350_3f32, 0.577_350_3, 0.577_350_3);
        assert!(Joint::revolute(written, Vector3::zeros()).check(0).is_ok());
    }
}
