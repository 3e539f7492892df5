//! The closed forms of the classes as straight-line kernels over a chain's
//! constants: what the derive's `analytic_ik` runs.
//!
//! Each class has a struct of the numbers its closed form needs that do not
//! depend on the target ([`ThreeParallelConstants`],
//! [`SphericalWristConstants`]): axes, points, the home pose folded into
//! tool-frame vectors, and the parts of the subproblems that are fixed by the
//! geometry (radii, centre angles and their sines and cosines, the
//! coefficients of the height equations). The derive computes them at compile
//! time for a chain of constants and writes them as literals (for a held
//! joint, as functions of its value: literals where they do not move with
//! it, a + b cos θ + c sin θ of its angle where they do); for a chain with
//! fields `new` computes them at run time from the joints. The kernels then
//! take the target only.
//!
//! Why a kernel over literal constants rather than fully expanded code: the
//! closed form has loops over the branch roots and tests that decide
//! exactness; written once here it is read, tested and proved once for every
//! chain, and the generated code holds only the chain's own numbers. The
//! kernels are `#[inline]` (the spherical wrist's `#[inline(always)]`: with
//! a second chain of the class in the same binary, `#[inline]` left it one
//! shared function over constants in memory, about 1000 instructions a
//! solve more), so the literals fold into them.
//!
//! What makes them cheaper than the generic class solvers in
//! [`classes`](super::classes) (which stay as the independent oracle):
//! - the sine and cosine of every solved angle come from the subproblem's own
//!   algebra (the atan2 arguments, or the addition formulas for
//!   centre ± half-width), never from a sin/cos call, and no rotation matrix
//!   is formed: a vector is turned by Rodrigues with the known sine and
//!   cosine;
//! - a root pair centre ± δ costs one atan2, and centres fixed by the
//!   geometry (the wrist's, the elbow's) cost none; where the wrist's axes
//!   allow it (ω4 and ω6 ⊥ ω5 for a spherical wrist; k and ω6 ⊥ ω5 for the
//!   UR family), the second wrist root's other angles are the first's plus
//!   π, with no subproblem;
//! - subproblem 1 takes one square root (its exactness tests on squares),
//!   where the generic solver takes four; for `f64` the atan2 is
//!   screwgen's table kernel ([`Real::atan2_of`], within 2 ulp), about 60
//!   instructions against glibc's 140;
//! - a held joint's value is inserted by the kernel as it pushes each
//!   solution (no second solution set);
//! - every angle is produced within (−π, π] (atan2, or one conditional turn),
//!   so the solution set stores them without a `round`.
//!
//! The exactness tests, the tolerances, the branch order and the labels are
//! those of the generic solvers, term by term, except in the spherical
//! wrist: there θ5 comes from its height equation (ω4 · R5 ω6 = ω4 · R_w ω6,
//! a centre fixed by the geometry, one atan2 for both roots) and θ4, θ6 from
//! one subproblem 1 each on vectors ⊥ their axes, where the generic solver
//! runs subproblem 2 (four subproblems 1) and two more subproblems 1. The
//! two roots come in subproblem 2's order with its labels; the wrist is exact
//! when the height's two roots are apart (sin δ above the singular
//! tolerance) and R_w ω6 is off the axis ω4 (the singularity where axes 4
//! and 6 line up), the radii and heights being equal by construction.

use nalgebra::{Matrix3, Vector3};

use crate::analysis::analytic_ik::classes::{meeting_point, perpendicular_to, Shoulder};
use crate::analysis::analytic_ik::solutions::{far_wrap, Branch, HeldJoint, IkSolutions};
use crate::analysis::analytic_ik::subproblems::Tolerances;
use crate::chain::joint::{Joint, JointKind};
use crate::geometry::se3::Se3;
use crate::scalar::real::{constant, tolerance, Real};

/// Whether the kernels may solve for `target` with `held`: every entry
/// finite, the rotation orthonormal with determinant +1 within
/// [`Se3::try_from_parts`]'s tolerance (a mirrored rotation has solutions
/// the kernels would call exact that miss the target by far), the held
/// value finite. Otherwise the set is empty. Index-free, inside the
/// firmware's no-panic proof.
#[inline(always)]
pub(crate) fn solvable<T: Real>(target: &Se3<T>, held: &Option<HeldJoint<T>>) -> bool {
    let rotation = &target.rotation;
    // The rotation's entries need no test of their own: a NaN or an
    // infinity among them makes a Gram entry NaN or infinite, which fails
    // its comparison below.
    let finite = target.translation.iter().all(|x| x.is_finite())
        && held.is_none_or(|held| held.value.is_finite());
    if !finite {
        return false;
    }
    let tolerance = tolerance::<T>();
    let one = T::one();
    let (x, y, z) = (rotation.column(0), rotation.column(1), rotation.column(2));
    // The Gram matrix RᵀR − I is symmetric: its six distinct entries.
    let near = |value: T| value.abs() <= tolerance;
    near(x.dot(&x) - one)
        && near(y.dot(&y) - one)
        && near(z.dot(&z) - one)
        && near(x.dot(&y))
        && near(x.dot(&z))
        && near(y.dot(&z))
        && x.cross(&y).dot(&z) > T::zero()
}

/// A vector turned about a fixed axis by an angle θ, as
/// `fixed + cos θ · cosine + sin θ · sine`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turned<T: Real> {
    /// The part that does not turn (with any fixed offset added).
    pub fixed: Vector3<T>,
    /// The coefficient of cos θ.
    pub cosine: Vector3<T>,
    /// The coefficient of sin θ.
    pub sine: Vector3<T>,
}

impl<T: Real> Turned<T> {
    /// v turned by +θ (`sign` = 1) or −θ (`sign` = −1) about the unit `axis`,
    /// then mapped by `map`, plus `offset`.
    fn of(
        axis: &Vector3<T>,
        v: &Vector3<T>,
        sign: T,
        map: &Matrix3<T>,
        offset: &Vector3<T>,
    ) -> Self {
        let along = axis * axis.dot(v);
        Self {
            fixed: map * along + offset,
            cosine: map * (v - along),
            sine: map * axis.cross(v) * sign,
        }
    }

    /// The part ⊥ the unit `axis`.
    fn across(self, axis: &Vector3<T>) -> Self {
        let across = |v: Vector3<T>| v - axis * axis.dot(&v);
        Self {
            fixed: across(self.fixed),
            cosine: across(self.cosine),
            sine: across(self.sine),
        }
    }

    #[inline(always)]
    fn at(&self, sin: T, cos: T) -> Vector3<T> {
        self.fixed + self.cosine * cos + self.sine * sin
    }
}

/// The coordinate axis a unit axis lies along.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Along {
    X,
    Y,
    Z,
}

/// Which coordinate axis `axis` is, with its sign (±1), if it is exactly
/// ±x, ±y or ±z: most arms' axes at the zero configuration. For the
/// literal constants of a chain of numbers the comparisons fold away and
/// the turns, projections and products below take the few operations of a
/// plane rotation: the general forms multiply by the zeros (a product with
/// 0.0 is not folded, it may be NaN or −0), three times the work. For
/// constants computed at run time they cost a few comparisons.
#[inline(always)]
fn along<T: Real>(axis: &Vector3<T>) -> Option<(Along, T)> {
    let (zero, one) = (T::zero(), T::one());
    if axis.x == zero && axis.y == zero && axis.z.abs() == one {
        Some((Along::Z, axis.z))
    } else if axis.x == zero && axis.z == zero && axis.y.abs() == one {
        Some((Along::Y, axis.y))
    } else if axis.y == zero && axis.z == zero && axis.x.abs() == one {
        Some((Along::X, axis.x))
    } else {
        None
    }
}

/// v turned about the unit `axis` by the angle whose sine and cosine are given.
#[inline(always)]
pub(super) fn turn<T: Real>(axis: &Vector3<T>, sin: T, cos: T, v: &Vector3<T>) -> Vector3<T> {
    match along(axis) {
        Some((Along::Z, sign)) => {
            let sin = sin * sign;
            Vector3::new(v.x * cos - v.y * sin, v.y * cos + v.x * sin, v.z)
        }
        Some((Along::Y, sign)) => {
            let sin = sin * sign;
            Vector3::new(v.x * cos + v.z * sin, v.y, v.z * cos - v.x * sin)
        }
        Some((Along::X, sign)) => {
            let sin = sin * sign;
            Vector3::new(v.x, v.y * cos - v.z * sin, v.z * cos + v.y * sin)
        }
        None => v * cos + axis.cross(v) * sin + axis * (axis.dot(v) * (T::one() - cos)),
    }
}

/// axis · v for a unit `axis`.
#[inline(always)]
fn axis_dot<T: Real>(axis: &Vector3<T>, v: &Vector3<T>) -> T {
    match along(axis) {
        Some((Along::Z, sign)) => v.z * sign,
        Some((Along::Y, sign)) => v.y * sign,
        Some((Along::X, sign)) => v.x * sign,
        None => axis.dot(v),
    }
}

/// The part of v ⊥ the unit `axis`, given axis · v.
#[inline(always)]
fn across<T: Real>(axis: &Vector3<T>, v: &Vector3<T>, along_axis: T) -> Vector3<T> {
    let zero = T::zero();
    match along(axis) {
        Some((Along::Z, _)) => Vector3::new(v.x, v.y, zero),
        Some((Along::Y, _)) => Vector3::new(v.x, zero, v.z),
        Some((Along::X, _)) => Vector3::new(zero, v.y, v.z),
        None => v - axis * along_axis,
    }
}

/// axis · (a × b) for a unit `axis`.
#[inline(always)]
fn axis_triple<T: Real>(axis: &Vector3<T>, a: &Vector3<T>, b: &Vector3<T>) -> T {
    match along(axis) {
        Some((Along::Z, sign)) => (a.x * b.y - a.y * b.x) * sign,
        Some((Along::Y, sign)) => (a.z * b.x - a.x * b.z) * sign,
        Some((Along::X, sign)) => (a.y * b.z - a.z * b.y) * sign,
        None => axis.dot(&a.cross(b)),
    }
}

/// The larger of two finite values: `maxsd`, where `max` (which returns
/// the other of a NaN) takes about ten instructions. The kernels' values
/// are finite ([`solvable`] checked the target).
#[inline(always)]
fn larger<T: Real>(a: T, b: T) -> T {
    if a > b {
        a
    } else {
        b
    }
}

/// An angle within (−3π, 3π] moved into (−π, π] (the generic wrap otherwise).
#[inline(always)]
fn wrapped<T: Real>(angle: T) -> T {
    let (pi, turn): (T, T) = (T::pi(), constant(core::f64::consts::TAU));
    let once = if angle > pi {
        angle - turn
    } else if angle <= -pi {
        angle + turn
    } else {
        angle
    };
    if once > pi || once <= -pi {
        far_wrap(angle)
    } else {
        once
    }
}

/// θ + π moved into (−π, π], for θ within it.
#[inline(always)]
fn half_turned<T: Real>(angle: T) -> T {
    if angle > T::zero() {
        angle - T::pi()
    } else {
        angle + T::pi()
    }
}

/// Up to two roots of a one-angle subproblem with their sines and cosines:
/// `angle[..count]`, the `+` root first.
#[derive(Clone, Copy, Debug)]
struct Roots<T> {
    angle: [T; 2],
    sin: [T; 2],
    cos: [T; 2],
    count: usize,
    exact: bool,
}

impl<T: Real> Roots<T> {
    fn one(angle: T, sin: T, cos: T, exact: bool) -> Self {
        Self {
            angle: [angle; 2],
            sin: [sin; 2],
            cos: [cos; 2],
            count: 1,
            exact,
        }
    }

    /// The roots' indices, `0..count`, bounded by 2 where the optimiser
    /// sees it: [`get`](Self::get) of them has no bounds check (a panic
    /// path the firmware's no-panic proof would find), and costs nothing.
    #[inline(always)]
    fn indices(&self) -> core::ops::Range<usize> {
        0..self.count.min(2)
    }

    /// (θ, sin θ, cos θ, branch) of root `i` (branch +1 for the `+` root,
    /// −1 for the `−` root, 0 when there is only one). With `i` from
    /// [`indices`](Self::indices), no bounds check survives.
    #[inline(always)]
    fn get(&self, i: usize) -> (T, T, T, i8) {
        let branch = if self.count == 2 { 1 - 2 * i as i8 } else { 0 };
        (self.angle[i], self.sin[i], self.cos[i], branch)
    }

    /// The roots of −θ.
    #[inline(always)]
    fn negated(mut self) -> Self {
        for i in 0..2 {
            self.angle[i] = wrapped(-self.angle[i]);
            self.sin[i] = -self.sin[i];
        }
        self
    }
}

/// The roots θ = centre ± δ of cos(θ − centre) = `cosine`, given the centre
/// with its sine and cosine (the generic `cosine_roots`).
#[inline(always)]
fn cosine_roots<T: Real>(
    centre: T,
    centre_sin: T,
    centre_cos: T,
    cosine: T,
    tolerances: &Tolerances<T>,
) -> Roots<T> {
    let one = T::one();
    if cosine.abs() > one {
        return if cosine > T::zero() {
            Roots::one(centre, centre_sin, centre_cos, false)
        } else {
            Roots::one(wrapped(centre + T::pi()), -centre_sin, -centre_cos, false)
        };
    }
    let sine = (one - cosine * cosine).sqrt();
    let half_width = sine.atan2_of(cosine);
    Roots {
        angle: [wrapped(centre + half_width), wrapped(centre - half_width)],
        sin: [
            centre_sin * cosine + centre_cos * sine,
            centre_sin * cosine - centre_cos * sine,
        ],
        cos: [
            centre_cos * cosine - centre_sin * sine,
            centre_cos * cosine + centre_sin * sine,
        ],
        count: 2,
        exact: sine > tolerances.singular,
    }
}

/// Subproblem 1, θ with rotate(k, θ, p) = q: (θ, sin θ, cos θ, exact), with
/// the generic solver's tests on squares: |p⊥| > s · scale as |p⊥|² > s²
/// scale², | |p⊥| − |q⊥| | ≤ r · scale as (|p⊥|² − |q⊥|²)² ≤ r² scale²
/// (|p⊥| + |q⊥|)², with |p⊥| |q⊥| = hypot(x, y) (the length sin θ and cos θ
/// are divided by), so one square root where the generic solver takes four.
#[inline(always)]
fn rotation_to_point<T: Real>(
    axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    tolerances: &Tolerances<T>,
) -> (T, T, T, bool) {
    let (p_along, q_along) = (axis_dot(axis, p), axis_dot(axis, q));
    let (p_perp, q_perp) = (across(axis, p, p_along), across(axis, q, q_along));
    let y = axis_triple(axis, &p_perp, &q_perp);
    let x = p_perp.dot(&q_perp);
    let scale_squared = larger(p.norm_squared(), q.norm_squared());
    let (p_squared, q_squared) = (p_perp.norm_squared(), q_perp.norm_squared());
    let length = (x * x + y * y).sqrt();
    let (singular, reach) = (tolerances.singular, tolerances.reach);
    let (radii, along) = (p_squared - q_squared, p_along - q_along);
    let two: T = constant(2.0);
    let exact = p_squared > singular * singular * scale_squared
        && radii * radii <= reach * reach * scale_squared * (p_squared + q_squared + two * length)
        && along * along <= reach * reach * scale_squared;
    let (sin, cos) = if length > T::zero() {
        (y / length, x / length)
    } else {
        (T::zero(), T::one())
    };
    (y.atan2_of(x), sin, cos, exact)
}

/// The fixed part of subproblem 4 for one axis, one vector and one
/// direction: d · rotate(k, θ, p) = cos θ · `cosine` + sin θ · `sine` + `fixed`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeightConstants<T: Real> {
    /// The coefficient of cos θ.
    pub cosine: T,
    /// The coefficient of sin θ.
    pub sine: T,
    /// The part that does not turn.
    pub fixed: T,
    /// |p|, for the tolerance's scale.
    pub length: T,
    /// hypot(cosine, sine).
    pub amplitude: T,
    /// atan2(sine, cosine).
    pub centre: T,
}

impl<T: Real> HeightConstants<T> {
    fn new(axis: &Vector3<T>, p: &Vector3<T>, direction: &Vector3<T>) -> Self {
        let p_perp = p - axis * axis.dot(p);
        let cosine = direction.dot(&p_perp);
        let sine = direction.dot(&axis.cross(&p_perp));
        Self {
            cosine,
            sine,
            fixed: direction.dot(&(p - p_perp)),
            length: p.norm(),
            amplitude: cosine.hypot(sine),
            centre: sine.atan2_of(cosine),
        }
    }

    /// θ with the height `height` (the generic `rotation_to_height`).
    #[inline(always)]
    fn roots(&self, height: T, tolerances: &Tolerances<T>) -> Roots<T> {
        let scale = larger(self.length, height.abs());
        if self.amplitude <= tolerances.singular * scale {
            return Roots::one(T::zero(), T::zero(), T::one(), false);
        }
        let (sin, cos) = (self.sine / self.amplitude, self.cosine / self.amplitude);
        cosine_roots(
            self.centre,
            sin,
            cos,
            (height - self.fixed) / self.amplitude,
            tolerances,
        )
    }
}

/// The fixed part of subproblem 3 for one axis and two vectors p, q:
/// θ with |rotate(k, θ, p) − q| = d.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistanceConstants<T: Real> {
    /// max(|p|, |q|).
    pub length: T,
    /// |p⊥| |q⊥|.
    pub radii: T,
    /// |p⊥|² + |q⊥|² + (k · (p − q))².
    pub squares: T,
    /// The angle from p⊥ to q⊥, with its sine and cosine.
    pub centre: T,
    /// sin of the centre.
    pub centre_sin: T,
    /// cos of the centre.
    pub centre_cos: T,
}

impl<T: Real> DistanceConstants<T> {
    fn new(axis: &Vector3<T>, p: &Vector3<T>, q: &Vector3<T>) -> Self {
        let (p_perp, q_perp) = (p - axis * axis.dot(p), q - axis * axis.dot(q));
        let along = axis.dot(&(p - q));
        let (p_radius, q_radius) = (p_perp.norm(), q_perp.norm());
        let (y, x) = (axis.dot(&p_perp.cross(&q_perp)), p_perp.dot(&q_perp));
        let length = (x * x + y * y).sqrt();
        let (centre_sin, centre_cos) = if length > T::zero() {
            (y / length, x / length)
        } else {
            (T::zero(), T::one())
        };
        Self {
            length: p.norm().max(q.norm()),
            radii: p_radius * q_radius,
            squares: p_radius * p_radius + q_radius * q_radius + along * along,
            centre: y.atan2_of(x),
            centre_sin,
            centre_cos,
        }
    }

    /// θ at the squared distance `distance_squared` (the generic
    /// `rotation_to_distance`).
    #[inline(always)]
    fn roots(&self, distance_squared: T, tolerances: &Tolerances<T>) -> Roots<T> {
        // scale² = max(|p|, |q|, d)², without the square root of d².
        let scale_squared = larger(self.length * self.length, distance_squared);
        if self.radii <= tolerances.singular * scale_squared {
            return Roots::one(T::zero(), T::zero(), T::one(), false);
        }
        let two: T = constant(2.0);
        let cosine = (self.squares - distance_squared) / (two * self.radii);
        cosine_roots(
            self.centre,
            self.centre_sin,
            self.centre_cos,
            cosine,
            tolerances,
        )
    }
}

/// The fixed part of the shoulder's subproblem 4: θ1 with
/// k · exp(−ξ1 θ1) x = k · p for the target point x (the generic
/// `shoulder_roots`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShoulderConstants<T: Real> {
    /// ω1.
    pub axis: Vector3<T>,
    /// q1.
    pub point: Vector3<T>,
    /// k − (k · ω1) ω1: the cos coefficient is this · (x − q1).
    pub cosine: Vector3<T>,
    /// k × ω1: the sin coefficient is this · (x − q1).
    pub sine: Vector3<T>,
    /// k · ω1.
    pub tilt: T,
    /// k · (p − q1).
    pub height: T,
}

impl<T: Real> ShoulderConstants<T> {
    fn new(first: &Joint<T>, direction: &Vector3<T>, point: &Vector3<T>) -> Self {
        let tilt = direction.dot(&first.axis);
        Self {
            axis: first.axis,
            point: first.point,
            cosine: direction - first.axis * tilt,
            sine: direction.cross(&first.axis),
            tilt,
            height: direction.dot(&(point - first.point)),
        }
    }

    #[inline(always)]
    fn roots(&self, target_point: &Vector3<T>, tolerances: &Tolerances<T>) -> Roots<T> {
        let v = target_point - self.point;
        let (cosine, sine) = (self.cosine.dot(&v), self.sine.dot(&v));
        let amplitude_squared = cosine * cosine + sine * sine;
        // amplitude ≤ s · max(|v|, |height|), on squares.
        let scale_squared = larger(v.norm_squared(), self.height * self.height);
        if amplitude_squared <= tolerances.singular * tolerances.singular * scale_squared {
            return Roots::one(T::zero(), T::zero(), T::one(), false);
        }
        let amplitude = amplitude_squared.sqrt();
        let fixed = self.tilt * axis_dot(&self.axis, &v);
        let (centre_sin, centre_cos) = (sine / amplitude, cosine / amplitude);
        cosine_roots(
            sine.atan2_of(cosine),
            centre_sin,
            centre_cos,
            (self.height - fixed) / amplitude,
            tolerances,
        )
        .negated()
    }
}

/// The constants of the three-parallel class (axes 2, 3, 4 parallel to k,
/// axes 5 and 6 meeting at p56, all revolute). Vectors named `tool_*` are
/// in the home tool frame: R0ᵀ (v − t0) for points, R0ᵀ v for directions,
/// so that R v + t = R_d v_tool + t_d for g = g_d g0⁻¹.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThreeParallelConstants<T: Real> {
    /// θ1 from the height of p56 along k.
    pub shoulder: ShoulderConstants<T>,
    /// p56 in the tool frame.
    pub tool_wrist_point: Vector3<T>,
    /// ω6 in the tool frame.
    pub tool_last_axis: Vector3<T>,
    /// R1 k, turned by θ1.
    pub lifted: Turned<T>,
    /// θ5 from k · R5 ω6 = k · R1ᵀ R ω6.
    pub wrist: HeightConstants<T>,
    /// R0ᵀ R5ᵀ k, turned by θ5.
    pub tool_back_direction: Turned<T>,
    /// The probe ⊥ k that θ2 + θ3 + θ4 turns.
    pub probe: Vector3<T>,
    /// R0ᵀ R5ᵀ probe, turned by θ5.
    pub tool_back_probe: Turned<T>,
    /// R0ᵀ (q6 − t0).
    pub tool_last_point: Vector3<T>,
    /// R0ᵀ (q5 − q6 + R5ᵀ (q4 − q5)), turned by θ5.
    pub tool_back_elbow: Turned<T>,
    /// q1 − q2.
    pub first_to_second: Vector3<T>,
    /// θ3 from the distance of the placed point of axis 4 from axis 2.
    pub elbow: DistanceConstants<T>,
    /// q3 − q2 + rotate(ω3, θ3, q4 − q3), turned by θ3.
    pub moved: Turned<T>,
    /// k = ω2.
    pub direction: Vector3<T>,
    /// k · ω3 (±1).
    pub sign3: T,
    /// k · ω4 (±1).
    pub sign4: T,
    /// k and ω6 both ⊥ ω5 (to 1e-12): the second wrist root's θ6 and
    /// θ2 + θ3 + θ4 are the first's plus π.
    pub symmetric: bool,
}

impl<T: Real> ThreeParallelConstants<T> {
    /// The constants of a chain in the class.
    #[inline(always)]
    pub fn new(joints: &[Joint<T>; 6], home_pose: &Se3<T>) -> Self {
        let [j1, j2, j3, j4, j5, j6] = joints;
        let one = T::one();
        let identity = Matrix3::identity();
        let zero = Vector3::zeros();
        let direction = j2.axis;
        let to_tool = home_pose.rotation.transpose();
        let wrist_point = meeting_point(j5, j6);
        let probe = perpendicular_to(&direction);
        Self {
            shoulder: ShoulderConstants::new(j1, &direction, &wrist_point),
            tool_wrist_point: to_tool * (wrist_point - home_pose.translation),
            tool_last_axis: to_tool * j6.axis,
            lifted: Turned::of(&j1.axis, &direction, one, &identity, &zero),
            wrist: HeightConstants::new(&j5.axis, &j6.axis, &direction),
            tool_back_direction: Turned::of(&j5.axis, &direction, -one, &to_tool, &zero),
            probe,
            tool_back_probe: Turned::of(&j5.axis, &probe, -one, &to_tool, &zero),
            tool_last_point: to_tool * (j6.point - home_pose.translation),
            tool_back_elbow: Turned::of(
                &j5.axis,
                &(j4.point - j5.point),
                -one,
                &to_tool,
                &(to_tool * (j5.point - j6.point)),
            ),
            first_to_second: j1.point - j2.point,
            elbow: DistanceConstants::new(&j3.axis, &(j4.point - j3.point), &(j2.point - j3.point)),
            moved: Turned::of(
                &j3.axis,
                &(j4.point - j3.point),
                one,
                &identity,
                &(j3.point - j2.point),
            ),
            direction,
            sign3: direction.dot(&j3.axis).signum(),
            sign4: direction.dot(&j4.axis).signum(),
            symmetric: j5.axis.dot(&direction).abs() < constant(1e-12)
                && j5.axis.dot(&j6.axis).abs() < constant(1e-12),
        }
    }

    /// Every solution for the tool pose `target` (the same set, order,
    /// flags and labels as [`three_parallel`](super::classes::three_parallel)).
    #[inline]
    pub fn solve(&self, target: &Se3<T>) -> IkSolutions<T, 6> {
        self.solve_holding(target, None)
    }

    /// [`solve`](Self::solve) for the six joints left by a `held` one of a
    /// 7-joint chain (N = 7; the constants are those of the six, moved by
    /// the held joint), the held value inserted in each solution.
    #[inline]
    // One pass over the shoulder, wrist and elbow roots. Split into the
    // wrist's rotation and the elbow's placement (two `#[inline(always)]`
    // methods) it read as well but took 5451 instructions a UR5 solve, not 5387
    // (callgrind, the ik-geo bench's count mode).
    // Long: its split cost instructions (above).
    pub fn solve_holding<const N: usize>(
        &self,
        target: &Se3<T>,
        held: Option<HeldJoint<T>>,
    ) -> IkSolutions<T, N> {
        let tolerances = Tolerances::of_scalar();
        let mut solutions = IkSolutions::empty_holding([true; 6], &held);
        if !solvable(target, &held) {
            return solutions;
        }
        let (rotation, translation) = (&target.rotation, &target.translation);
        let target_point = rotation * self.tool_wrist_point + translation;
        let last_axis = rotation * self.tool_last_axis;
        let first_axis = &self.shoulder.axis;
        let shoulders = self.shoulder.roots(&target_point, &tolerances);
        for i1 in shoulders.indices() {
            let (theta1, sin1, cos1, shoulder) = shoulders.get(i1);
            let lifted = self.lifted.at(sin1, cos1);
            let wrists = self.wrist.roots(lifted.dot(&last_axis), &tolerances);
            // R_dᵀ R1 k: the direction θ6 turns onto R0ᵀ R5ᵀ k.
            let tool_lifted = rotation.tr_mul(&lifted);
            // The first wrist root's θ6 (with its sine, cosine and flag)
            // and θ2 + θ3 + θ4 (with its flag).
            let mut first_wrist: Option<FirstWrist<T>> = None;
            for i5 in wrists.indices() {
                let (theta5, sin5, cos5, wrist) = wrists.get(i5);
                let ((theta6, sin6, cos6, exact6), (theta234, exact234)) = match first_wrist {
                    // k, ω6 ⊥ ω5: Rot(k, π) Rot(ω5, θ5) Rot(ω6, π) = Rot(ω5, 2c − θ5)
                    // with 2c − θ5 the other root of the height, so
                    // (θ234 + π, θ5', θ6 + π) is its solution of the rotation.
                    Some(((theta6, sin6, cos6, exact6), (theta234, exact234)))
                        if self.symmetric =>
                    {
                        (
                            (half_turned(theta6), -sin6, -cos6, exact6),
                            (half_turned(theta234), exact234),
                        )
                    }
                    _ => {
                        let sixth = rotation_to_point(
                            &self.tool_last_axis,
                            &tool_lifted,
                            &self.tool_back_direction.at(sin5, cos5),
                            &tolerances,
                        );
                        let (_, sin6, cos6, _) = sixth;
                        // R1ᵀ R R6ᵀ R5ᵀ probe: θ2 + θ3 + θ4 turns the probe onto it.
                        let turned_probe = turn(
                            first_axis,
                            -sin1,
                            cos1,
                            &(rotation
                                * turn(
                                    &self.tool_last_axis,
                                    -sin6,
                                    cos6,
                                    &self.tool_back_probe.at(sin5, cos5),
                                )),
                        );
                        let (theta234, _, _, exact234) = rotation_to_point(
                            &self.direction,
                            &self.probe,
                            &turned_probe,
                            &tolerances,
                        );
                        (sixth, (theta234, exact234))
                    }
                };
                first_wrist = Some(((theta6, sin6, cos6, exact6), (theta234, exact234)));
                let back = |v: Vector3<T>| turn(&self.tool_last_axis, -sin6, cos6, &v);
                // Where exp(ξ2 θ2) exp(ξ3 θ3) puts the point q4 of axis 4, from q2.
                let placed = self.first_to_second
                    + turn(
                        first_axis,
                        -sin1,
                        cos1,
                        &(rotation
                            * (self.tool_last_point + back(self.tool_back_elbow.at(sin5, cos5)))
                            + translation
                            - self.shoulder.point),
                    );
                let elbows = self.elbow.roots(placed.norm_squared(), &tolerances);
                for i3 in elbows.indices() {
                    let (theta3, sin3, cos3, elbow) = elbows.get(i3);
                    let (theta2, _, _, exact2) = rotation_to_point(
                        &self.direction,
                        &self.moved.at(sin3, cos3),
                        &placed,
                        &tolerances,
                    );
                    let theta4 = wrapped(self.sign4 * (theta234 - theta2 - self.sign3 * theta3));
                    let exact = shoulders.exact
                        && wrists.exact
                        && exact6
                        && exact234
                        && elbows.exact
                        && exact2;
                    solutions.push_holding(
                        [theta1, theta2, theta3, theta4, theta5, theta6],
                        exact,
                        Branch {
                            shoulder,
                            elbow,
                            wrist,
                        },
                        &held,
                    );
                }
            }
        }
        solutions
    }
}

/// The first wrist root's (θ6, sin θ6, cos θ6, exact) and (θ2 + θ3 + θ4,
/// exact) in the three-parallel kernel.
type FirstWrist<T> = ((T, T, T, bool), (T, bool));

/// How joint 3 of a spherical-wrist arm moves the wrist centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ElbowConstants<T: Real> {
    /// A revolute joint 3: the distance subproblem, and the wrist centre
    /// relative to the shoulder point (q2 for the parallel shoulder) turned
    /// by θ3.
    Revolute {
        /// θ3 from the distance of the wrist centre from the shoulder point.
        distance: DistanceConstants<T>,
        /// The wrist centre moved by θ3, from the shoulder point.
        moved: Turned<T>,
    },
    /// A prismatic joint 3 along `direction`: the slide to a distance.
    Prismatic {
        /// v3.
        direction: Vector3<T>,
        /// p_w − the shoulder point.
        offset: Vector3<T>,
        /// v3 · offset.
        half_b: T,
        /// |offset|².
        offset_squared: T,
    },
}

/// The constants of the spherical-wrist classes (axes 4, 5, 6 meeting at
/// the wrist centre p_w, revolute), placed by the shoulder joints 1 to 3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalWristConstants<T: Real> {
    /// ω1 to ω6.
    pub axes: [Vector3<T>; 6],
    /// Joint 3 revolute.
    pub revolute3: bool,
    /// p_w in the tool frame.
    pub tool_wrist_point: Vector3<T>,
    /// The shoulder point: where axes 1 and 2 meet, or q2 (parallel shoulder).
    pub shoulder_point: Vector3<T>,
    /// θ1 from the height along ω2 (parallel shoulder only).
    pub shoulder: Option<ShoulderConstants<T>>,
    /// How joint 3 moves the wrist centre.
    pub elbow: ElbowConstants<T>,
    /// ω6 in the tool frame.
    pub tool_last_axis: Vector3<T>,
    /// θ5 from ω4 · R5 ω6 = ω4 · R_w ω6 (R_w = R4 R5 R6, the wrist's rotation).
    pub wrist: HeightConstants<T>,
    /// R5 ω6 ⊥ ω4, turned by θ5 (θ4 turns it onto R_w ω6 ⊥ ω4).
    pub fifth_last: Turned<T>,
    /// ω4 and ω6 both ⊥ ω5 (to 1e-12): the second root's θ4 and θ6 are
    /// the first's plus π.
    pub symmetric: bool,
    /// R0ᵀ R5ᵀ ω4 ⊥ R0ᵀ ω6, turned by θ5 (θ6 turns R0ᵀ R_wᵀ ω4 ⊥ R0ᵀ ω6
    /// onto it).
    pub tool_back_fourth: Turned<T>,
}

impl<T: Real> SphericalWristConstants<T> {
    /// The constants of a chain in the class with this `shoulder`.
    #[inline(always)]
    pub fn new(joints: &[Joint<T>; 6], home_pose: &Se3<T>, shoulder: Shoulder) -> Self {
        let [j1, j2, j3, ..] = joints;
        let to_tool = home_pose.rotation.transpose();
        let wrist_point = meeting_point(&joints[3], &joints[4]);
        let (shoulder_point, shoulder_constants) = match shoulder {
            Shoulder::Intersecting => (meeting_point(j1, j2), None),
            Shoulder::ParallelElbow => (
                j2.point,
                Some(ShoulderConstants::new(j1, &j2.axis, &wrist_point)),
            ),
        };
        let revolute3 = matches!(j3.kind, JointKind::Revolute);
        let elbow = if revolute3 {
            ElbowConstants::Revolute {
                distance: DistanceConstants::new(
                    &j3.axis,
                    &(wrist_point - j3.point),
                    &(shoulder_point - j3.point),
                ),
                moved: Turned::of(
                    &j3.axis,
                    &(wrist_point - j3.point),
                    T::one(),
                    &Matrix3::identity(),
                    &(j3.point - shoulder_point),
                ),
            }
        } else {
            let offset = wrist_point - shoulder_point;
            ElbowConstants::Prismatic {
                direction: j3.axis,
                offset,
                half_b: j3.axis.dot(&offset),
                offset_squared: offset.norm_squared(),
            }
        };
        let (fourth, fifth, last) = (&joints[3].axis, &joints[4].axis, &joints[5].axis);
        let (zero, identity) = (Vector3::zeros(), Matrix3::identity());
        Self {
            axes: core::array::from_fn(|i| joints[i].axis),
            revolute3,
            tool_wrist_point: to_tool * (wrist_point - home_pose.translation),
            shoulder_point,
            shoulder: shoulder_constants,
            elbow,
            tool_last_axis: to_tool * last,
            wrist: HeightConstants::new(fifth, last, fourth),
            fifth_last: Turned::of(fifth, last, T::one(), &identity, &zero).across(fourth),
            symmetric: fifth.dot(fourth).abs() < constant(1e-12)
                && fifth.dot(last).abs() < constant(1e-12),
            tool_back_fourth: Turned::of(fifth, fourth, -T::one(), &to_tool, &zero)
                .across(&(to_tool * last)),
        }
    }

    /// θ3 at the squared distance of the wrist centre from the shoulder
    /// point, and the wrist centre moved by it (from the shoulder point).
    #[inline(always)]
    fn elbows(&self, distance_squared: T, tolerances: &Tolerances<T>) -> Roots<T> {
        match &self.elbow {
            ElbowConstants::Revolute { distance, .. } => {
                distance.roots(distance_squared, tolerances)
            }
            ElbowConstants::Prismatic {
                half_b,
                offset_squared,
                ..
            } => {
                let discriminant = *half_b * *half_b - (*offset_squared - distance_squared);
                let scale = offset_squared.sqrt().max(distance_squared.sqrt());
                let (zero, one) = (T::zero(), T::one());
                if discriminant < zero {
                    return Roots::one(-*half_b, zero, one, false);
                }
                let root = discriminant.sqrt();
                Roots {
                    angle: [-*half_b + root, -*half_b - root],
                    sin: [zero; 2],
                    cos: [one; 2],
                    count: 2,
                    exact: root > tolerances.singular * scale,
                }
            }
        }
    }

    #[inline(always)]
    fn moved(&self, theta3: T, sin3: T, cos3: T) -> Vector3<T> {
        match &self.elbow {
            ElbowConstants::Revolute { moved, .. } => moved.at(sin3, cos3),
            ElbowConstants::Prismatic {
                direction, offset, ..
            } => offset + direction * theta3,
        }
    }

    /// Every solution for the tool pose `target` (the same set, order,
    /// flags and labels as [`spherical_wrist`](super::classes::spherical_wrist),
    /// the wrist's exactness decided as the module docs say).
    #[inline(always)]
    pub fn solve(&self, target: &Se3<T>) -> IkSolutions<T, 6> {
        self.solve_holding(target, None)
    }

    /// The placements of the wrist centre, written into `positions`: up to
    /// four (θ1, θ2, θ3, their sines and cosines, exact, shoulder, elbow);
    /// how many. (Into the caller's array: returned by value, the array was
    /// copied, 64 instructions a solve.)
    #[inline(always)]
    fn positions(
        &self,
        target_point: &Vector3<T>,
        tolerances: &Tolerances<T>,
        positions: &mut [Position<T>; 4],
    ) -> usize {
        let [axis1, axis2, ..] = &self.axes;
        let mut count = 0;
        match &self.shoulder {
            None => {
                let reach = target_point - self.shoulder_point;
                let elbows = self.elbows(reach.norm_squared(), tolerances);
                for i3 in elbows.indices() {
                    let (theta3, sin3, cos3, elbow) = elbows.get(i3);
                    let moved = self.moved(theta3, sin3, cos3);
                    let (pairs, pair_count, exact) =
                        two_rotations(axis1, axis2, &moved, &reach, tolerances);
                    for (first, second, branch) in &pairs[..pair_count] {
                        positions[count] = (
                            [first.0, second.0, theta3],
                            [first.1, second.1, sin3],
                            [first.2, second.2, cos3],
                            exact && elbows.exact,
                            *branch,
                            elbow,
                        );
                        count += 1;
                    }
                }
            }
            Some(shoulder) => {
                let shoulders = shoulder.roots(target_point, tolerances);
                for i1 in shoulders.indices() {
                    let (theta1, sin1, cos1, branch) = shoulders.get(i1);
                    let placed = shoulder.point
                        + turn(axis1, -sin1, cos1, &(target_point - shoulder.point))
                        - self.shoulder_point;
                    let elbows = self.elbows(placed.norm_squared(), tolerances);
                    for i3 in elbows.indices() {
                        let (theta3, sin3, cos3, elbow) = elbows.get(i3);
                        let moved = self.moved(theta3, sin3, cos3);
                        let (theta2, sin2, cos2, exact2) =
                            rotation_to_point(axis2, &moved, &placed, tolerances);
                        positions[count] = (
                            [theta1, theta2, theta3],
                            [sin1, sin2, sin3],
                            [cos1, cos2, cos3],
                            shoulders.exact && elbows.exact && exact2,
                            branch,
                            elbow,
                        );
                        count += 1;
                    }
                }
            }
        }
        count
    }

    /// The wrist's (θ4, θ5, θ6) for a placement of joints 1 to 3 (their
    /// sines and cosines), up to two, written into `triples`; how many, and
    /// whether exact: θ5 from the height
    /// of R_w ω6 along ω4 (R4 keeps ω4); then θ4 turns R5 ω6 onto R_w ω6
    /// and θ6 turns R0ᵀ R_wᵀ ω4 onto R0ᵀ R5ᵀ ω4 (subproblem 1 on the parts ⊥
    /// the axis, formed before any product, for the angles near the
    /// singularity), both with their heights equal by θ5, so that only the
    /// radius (the wrist's singularity) decides exactness.
    #[inline(always)]
    fn wrists(
        &self,
        rotation: &Matrix3<T>,
        last_axis: &Vector3<T>,
        (sin, cos): (&[T; 3], &[T; 3]),
        tolerances: &Tolerances<T>,
        triples: &mut [(T, T, T); 2],
    ) -> (usize, bool) {
        let [axis1, axis2, axis3, axis4, _, _] = &self.axes;
        // R_w ω6 = (R1 R2 R3)ᵀ R ω6, and R0ᵀ R_wᵀ ω4 = R_dᵀ R1 R2 R3 ω4.
        let wrist_axis = {
            let v = turn(axis1, -sin[0], cos[0], last_axis);
            let v = turn(axis2, -sin[1], cos[1], &v);
            if self.revolute3 {
                turn(axis3, -sin[2], cos[2], &v)
            } else {
                v
            }
        };
        let tool_fourth = {
            let v = if self.revolute3 {
                turn(axis3, sin[2], cos[2], axis4)
            } else {
                *axis4
            };
            let v = turn(axis2, sin[1], cos[1], &v);
            rotation.tr_mul(&turn(axis1, sin[0], cos[0], &v))
        };
        let height = axis_dot(axis4, &wrist_axis);
        let fifths = self.wrist.roots(height, tolerances);
        let wrist_across = across(axis4, &wrist_axis, height);
        let wrist_exact =
            fifths.exact && wrist_across.norm_squared() > tolerances.singular * tolerances.singular;
        let tool_last = &self.tool_last_axis;
        let fourth_across = across(tool_last, &tool_fourth, axis_dot(tool_last, &tool_fourth));
        // Subproblem 2's branch + (first) is the root c − δ of the height.
        let first = fifths.count - 1;
        for i in 0..fifths.count {
            let (theta5, sin5, cos5, _) = fifths.get(first - i);
            triples[i] = if i == 1 && self.symmetric {
                // ω4, ω6 ⊥ ω5: Rot(ω4, π) Rot(ω6, π) = Rot(ω5, 2c), so
                // (θ4 + π, 2c − θ5, θ6 + π) is the other root.
                let (theta4, _, theta6) = triples[0];
                (half_turned(theta4), theta5, half_turned(theta6))
            } else {
                let p = self.fifth_last.at(sin5, cos5);
                let q = self.tool_back_fourth.at(sin5, cos5);
                (
                    axis_triple(axis4, &p, &wrist_across).atan2_of(p.dot(&wrist_across)),
                    theta5,
                    axis_triple(tool_last, &fourth_across, &q).atan2_of(fourth_across.dot(&q)),
                )
            };
        }
        (fifths.count, wrist_exact)
    }

    /// [`solve`](Self::solve) for the six joints left by a `held` one of a
    /// 7-joint chain (N = 7; the constants are those of the six, moved by
    /// the held joint), the held value inserted in each solution.
    #[inline(always)]
    pub fn solve_holding<const N: usize>(
        &self,
        target: &Se3<T>,
        held: Option<HeldJoint<T>>,
    ) -> IkSolutions<T, N> {
        let tolerances = Tolerances::of_scalar();
        let mut revolute = [true; 6];
        revolute[2] = self.revolute3;
        let mut solutions = IkSolutions::empty_holding(revolute, &held);
        if !solvable(target, &held) {
            return solutions;
        }
        let (rotation, translation) = (&target.rotation, &target.translation);
        let target_point = rotation * self.tool_wrist_point + translation;
        let zero = T::zero();
        let mut positions = [([zero; 3], [zero; 3], [zero; 3], false, 0i8, 0i8); 4];
        let count = self.positions(&target_point, &tolerances, &mut positions);
        let last_axis = rotation * self.tool_last_axis;
        let mut triples = [(zero, zero, zero); 2];
        for (theta, sin, cos, position_exact, shoulder, elbow) in &positions[..count] {
            let (wrist_count, wrist_exact) =
                self.wrists(rotation, &last_axis, (sin, cos), &tolerances, &mut triples);
            for (i, (theta4, theta5, theta6)) in triples.iter().enumerate().take(wrist_count) {
                let wrist = if wrist_count == 2 { 1 - 2 * i as i8 } else { 0 };
                solutions.push_holding(
                    [theta[0], theta[1], theta[2], *theta4, *theta5, *theta6],
                    *position_exact && wrist_exact,
                    Branch {
                        shoulder: *shoulder,
                        elbow: *elbow,
                        wrist,
                    },
                    &held,
                );
            }
        }
        solutions
    }
}

/// A placement of a spherical wrist's joints 1 to 3: (θ, sin θ, cos θ of
/// each, exact, shoulder branch, elbow branch).
type Position<T> = ([T; 3], [T; 3], [T; 3], bool, i8, i8);

/// (θ, sin θ, cos θ) of one angle.
type Angle<T> = (T, T, T);

/// Up to two (first, second, branch) pairs of subproblem 2, how many, and
/// whether exact.
type AnglePairs<T> = ([(Angle<T>, Angle<T>, i8); 2], usize, bool);

/// Up to two (first, second, branch) pairs of subproblem 2 with angles of
/// type `A`, how many, whether exact, and the margin.
type PairsWithMargin<A, T> = ([(A, A, i8); 2], usize, bool, T);

/// Subproblem 2 with each angle's sine and cosine: [`two_rotations_by`]
/// with the kernels' subproblem 1.
#[inline(always)]
fn two_rotations<T: Real>(
    first_axis: &Vector3<T>,
    second_axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    tolerances: &Tolerances<T>,
) -> AnglePairs<T> {
    let (pairs, count, exact, _) =
        two_rotations_by::<T, WithSinCos>(first_axis, second_axis, p, q, tolerances);
    (pairs, count, exact)
}

/// Subproblem 1 as [`two_rotations_by`] takes it, the angle in the form
/// its caller keeps. A trait rather than a closure or a function passed
/// as `impl Fn`: its `#[inline(always)]` holds, where LLVM left the
/// `Fn::call` of a function outlined (17 % more instructions a solve of
/// the spherical wrist).
pub(super) trait Subproblem1<T: Real> {
    /// The angle: θ alone, or θ with its sine and cosine.
    type Angle: Copy;
    /// What fills the unused pair.
    fn none() -> Self::Angle;
    /// θ with rotate(k, θ, p) = q, and whether exact.
    fn angle(
        axis: &Vector3<T>,
        p: &Vector3<T>,
        q: &Vector3<T>,
        tolerances: &Tolerances<T>,
    ) -> (Self::Angle, bool);
}

/// The kernels' subproblem 1, [`rotation_to_point`]: θ, sin θ, cos θ.
struct WithSinCos;

impl<T: Real> Subproblem1<T> for WithSinCos {
    type Angle = Angle<T>;

    #[inline(always)]
    fn none() -> Angle<T> {
        (T::zero(), T::zero(), T::one())
    }

    #[inline(always)]
    fn angle(
        axis: &Vector3<T>,
        p: &Vector3<T>,
        q: &Vector3<T>,
        tolerances: &Tolerances<T>,
    ) -> (Angle<T>, bool) {
        let (theta, sin, cos, exact) = rotation_to_point(axis, p, q, tolerances);
        ((theta, sin, cos), exact)
    }
}

/// Subproblem 2: (θ1, θ2) with rotate(k1, θ1, rotate(k2, θ2, p)) = q for
/// two axes through one point (not parallel), subproblem 1 by `S`. The one implementation of the generic
/// [`two_rotations`](super::subproblems::two_rotations) (angle only) and
/// of the kernels' (with sine and cosine). Up to two pairs, `+` first,
/// how many, whether exact (false when
/// there is no exact pair and the least-squares one is returned, at a
/// double root, or when an angle is undetermined), and how far inside its
/// reach q is: γ² |k1 × k2|² / max(|p|, |q|)² (positive with two pairs,
/// negative with none), γ the pairs' component along k1 × k2.
#[inline(always)]
pub(super) fn two_rotations_by<T: Real, S: Subproblem1<T>>(
    first_axis: &Vector3<T>,
    second_axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    tolerances: &Tolerances<T>,
) -> PairsWithMargin<S::Angle, T> {
    // c = rotate(k2, θ2, p) = rotate(k1, −θ1, q) = α k1 + β k2 + γ k1 × k2.
    let cross = first_axis.cross(second_axis);
    let cosine = first_axis.dot(second_axis);
    let sine_squared = cross.norm_squared();
    let (along_first, along_second) = (axis_dot(first_axis, q), axis_dot(second_axis, p));
    let alpha = (along_first - cosine * along_second) / sine_squared;
    let beta = (along_second - cosine * along_first) / sine_squared;
    let two: T = constant(2.0);
    let (p_norm, q_norm) = (p.norm(), q.norm());
    let scale = larger(p_norm, q_norm);
    let rest = p.norm_squared() - alpha * alpha - beta * beta - two * alpha * beta * cosine;
    let gamma_squared = rest / sine_squared;
    let mut exact = (p_norm - q_norm).abs() <= tolerances.reach * scale;
    let gamma = if gamma_squared >= T::zero() {
        gamma_squared.sqrt()
    } else {
        exact = false;
        T::zero()
    };
    if gamma * sine_squared.sqrt() <= tolerances.singular * scale {
        exact = false;
    }
    let in_plane = first_axis * alpha + second_axis * beta;
    let mut pairs = [(S::none(), S::none(), 0i8); 2];
    let count = if gamma > T::zero() { 2 } else { 1 };
    for (index, sign) in [(0usize, T::one()), (1, -T::one())].into_iter().take(count) {
        let c = in_plane + cross * (sign * gamma);
        let (second, second_exact) = S::angle(second_axis, p, &c, tolerances);
        let (first, first_exact) = S::angle(first_axis, &c, q, tolerances);
        exact &= second_exact && first_exact;
        let branch = if count == 2 { [1, -1][index] } else { 0 };
        pairs[index] = (first, second, branch);
    }
    (pairs, count, exact, rest / (scale * scale))
}
