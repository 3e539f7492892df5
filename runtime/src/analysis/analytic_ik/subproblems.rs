//! The canonical geometric subproblems of closed-form inverse kinematics
//! (Paden–Kahan 1–3, and 4: a rotated point at a given height), generic over
//! the scalar, each returning every solution with an exact/least-squares flag.
//!
//! Vectors are taken relative to a point on the rotation axis; `rotate(k, θ,
//! p)` turns p by θ about the unit axis k (right-handed).

use nalgebra::Vector3;

use crate::analysis::analytic_ik::kernels::{two_rotations_by, Subproblem1};
use crate::scalar::real::{constant, is_double_precision, Real};

/// The tolerances the subproblems judge exactness with, relative to the
/// lengths involved: `reach` for data that do not quite agree (a target out
/// of reach), `singular` for a double root or an undetermined angle (a
/// singular configuration). f64: 1e-8 and 1e-5; f32: 1e-4 and 3e-3.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tolerances<T> {
    pub(crate) reach: T,
    pub(crate) singular: T,
}

impl<T: Real> Tolerances<T> {
    pub(crate) fn of_scalar() -> Self {
        if is_double_precision::<T>() {
            Self {
                reach: constant(1e-8),
                singular: constant(1e-5),
            }
        } else {
            Self {
                reach: constant(1e-4),
                singular: constant(3e-3),
            }
        }
    }
}

/// Up to two solutions of a one-angle subproblem: `values[..count]`, the
/// root with `+` first; `exact` is false for a least-squares answer (no
/// exact solution, or a double root within the singular tolerance).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Roots<T> {
    pub(crate) values: [T; 2],
    pub(crate) count: usize,
    pub(crate) exact: bool,
}

impl<T: Real> Roots<T> {
    fn one(value: T, exact: bool) -> Self {
        Self {
            values: [value, value],
            count: 1,
            exact,
        }
    }

    fn pair(centre: T, half_width: T, exact: bool) -> Self {
        Self {
            values: [centre + half_width, centre - half_width],
            count: 2,
            exact,
        }
    }

    /// The roots with their branch signs (+1 for the `+` root, −1 for the
    /// `−` root, 0 when there is only one).
    pub(crate) fn iter(&self) -> impl Iterator<Item = (T, i8)> + '_ {
        let signs: [i8; 2] = if self.count == 2 { [1, -1] } else { [0, 0] };
        (0..self.count).map(move |i| (self.values[i], signs[i]))
    }
}

/// p turned by θ about the unit axis k (Rodrigues).
#[inline(always)]
pub(crate) fn rotate<T: Real>(axis: &Vector3<T>, angle: T, p: &Vector3<T>) -> Vector3<T> {
    let (sin, cos) = angle.sin_cos_of();
    p * cos + axis.cross(p) * sin + axis * (axis.dot(p) * (T::one() - cos))
}

/// The part of p perpendicular to the unit axis k.
#[inline(always)]
fn perpendicular<T: Real>(axis: &Vector3<T>, p: &Vector3<T>) -> Vector3<T> {
    p - axis * axis.dot(p)
}

/// The roots of cos(θ − centre) = cosine: two, one (|cosine| = 1 within the
/// singular tolerance or beyond 1: the least-squares root), flagged.
#[inline(always)]
fn cosine_roots<T: Real>(centre: T, cosine: T, tolerances: &Tolerances<T>) -> Roots<T> {
    let one = T::one();
    if cosine.abs() > one {
        let root = if cosine > T::zero() {
            centre
        } else {
            centre + T::pi()
        };
        return Roots::one(root, false);
    }
    let sine = (one - cosine * cosine).sqrt();
    let half_width = sine.atan2(cosine);
    Roots::pair(centre, half_width, sine > tolerances.singular)
}

/// How far inside its reach a cosine is: 1 − |cosine|, positive where
/// [`cosine_roots`] has two roots, negative out of reach.
#[inline(always)]
fn cosine_margin<T: Real>(cosine: T) -> T {
    T::one() - cosine.abs()
}

/// Subproblem 1: θ with rotate(k, θ, p) = q. Least squares (the angle
/// between the projections of p and q on the plane ⊥ k) when the
/// components along k or the distances from the axis differ, or when p
/// lies on the axis (any θ; 0 is returned).
#[inline(always)]
pub(crate) fn rotation_to_point<T: Real>(
    axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    tolerances: &Tolerances<T>,
) -> (T, bool) {
    let (p_perp, q_perp) = (perpendicular(axis, p), perpendicular(axis, q));
    let angle = axis.dot(&p_perp.cross(&q_perp)).atan2(p_perp.dot(&q_perp));
    let scale = p.norm().max(q.norm());
    let (p_radius, q_radius) = (p_perp.norm(), q_perp.norm());
    let exact = p_radius > tolerances.singular * scale
        && (p_radius - q_radius).abs() <= tolerances.reach * scale
        && (axis.dot(p) - axis.dot(q)).abs() <= tolerances.reach * scale;
    (angle, exact)
}

/// Subproblem 3: θ with |rotate(k, θ, p) − q| = d. Two roots, or the one
/// that comes closest.
#[inline(always)]
pub(crate) fn rotation_to_distance<T: Real>(
    axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    distance: T,
    tolerances: &Tolerances<T>,
) -> Roots<T> {
    rotation_to_distance_with_margin(axis, p, q, distance, tolerances).0
}

/// [`rotation_to_distance`] and how far inside its reach the distance is:
/// 1 − |cos(θ − centre)| (dimensionless, continuous in the data: positive
/// with two roots, negative out of reach; −1 when θ is undetermined).
#[inline(always)]
pub(crate) fn rotation_to_distance_with_margin<T: Real>(
    axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    distance: T,
    tolerances: &Tolerances<T>,
) -> (Roots<T>, T) {
    let (p_perp, q_perp) = (perpendicular(axis, p), perpendicular(axis, q));
    let along = axis.dot(&(p - q));
    let (p_radius, q_radius) = (p_perp.norm(), q_perp.norm());
    let scale = p.norm().max(q.norm()).max(distance);
    if p_radius * q_radius <= tolerances.singular * scale * scale {
        return (Roots::one(T::zero(), false), -T::one());
    }
    let centre = axis.dot(&p_perp.cross(&q_perp)).atan2(p_perp.dot(&q_perp));
    let two: T = constant(2.0);
    let in_plane = distance * distance - along * along;
    let cosine =
        (p_radius * p_radius + q_radius * q_radius - in_plane) / (two * p_radius * q_radius);
    (
        cosine_roots(centre, cosine, tolerances),
        cosine_margin(cosine),
    )
}

/// Subproblem 4: θ with d · rotate(k, θ, p) = h for a unit direction d.
#[inline(always)]
pub(crate) fn rotation_to_height<T: Real>(
    axis: &Vector3<T>,
    p: &Vector3<T>,
    direction: &Vector3<T>,
    height: T,
    tolerances: &Tolerances<T>,
) -> Roots<T> {
    rotation_to_height_with_margin(axis, p, direction, height, tolerances).0
}

/// [`rotation_to_height`] and how far inside its reach the height is, as
/// [`rotation_to_distance_with_margin`]'s.
#[inline(always)]
pub(crate) fn rotation_to_height_with_margin<T: Real>(
    axis: &Vector3<T>,
    p: &Vector3<T>,
    direction: &Vector3<T>,
    height: T,
    tolerances: &Tolerances<T>,
) -> (Roots<T>, T) {
    let p_perp = perpendicular(axis, p);
    let cos_coefficient = direction.dot(&p_perp);
    let sin_coefficient = direction.dot(&axis.cross(&p_perp));
    let fixed = direction.dot(&(p - p_perp));
    let amplitude = cos_coefficient.hypot(sin_coefficient);
    let scale = p.norm().max(height.abs());
    if amplitude <= tolerances.singular * scale {
        return (Roots::one(T::zero(), false), -T::one());
    }
    let centre = sin_coefficient.atan2(cos_coefficient);
    let cosine = (height - fixed) / amplitude;
    (
        cosine_roots(centre, cosine, tolerances),
        cosine_margin(cosine),
    )
}

/// Subproblem 2: (θ1, θ2) with rotate(k1, θ1, rotate(k2, θ2, p)) = q for two
/// axes through one point (not parallel). Up to two pairs, `+` first; the
/// flag is false when there is no exact pair (the least-squares one is
/// returned), at a double root, or when an angle is undetermined.
#[inline(always)]
pub(crate) fn two_rotations<T: Real>(
    first_axis: &Vector3<T>,
    second_axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    tolerances: &Tolerances<T>,
) -> ([(T, T, i8); 2], usize, bool) {
    let (pairs, count, exact, _) =
        two_rotations_with_margin(first_axis, second_axis, p, q, tolerances);
    (pairs, count, exact)
}

/// [`two_rotations`] and how far inside its reach q is: γ² |k1 × k2|² /
/// max(|p|, |q|)² (positive with two pairs, negative with none), where γ
/// is the pairs' component along k1 × k2 ([`two_rotations_by`], which the
/// kernels share, with this module's subproblem 1).
#[inline(always)]
pub(crate) fn two_rotations_with_margin<T: Real>(
    first_axis: &Vector3<T>,
    second_axis: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    tolerances: &Tolerances<T>,
) -> ([(T, T, i8); 2], usize, bool, T) {
    two_rotations_by::<T, AngleOnly>(first_axis, second_axis, p, q, tolerances)
}

/// This module's subproblem 1, [`rotation_to_point`] (the angle alone),
/// for [`two_rotations_by`].
struct AngleOnly;

impl<T: Real> Subproblem1<T> for AngleOnly {
    type Angle = T;

    #[inline(always)]
    fn none() -> T {
        T::zero()
    }

    #[inline(always)]
    fn angle(
        axis: &Vector3<T>,
        p: &Vector3<T>,
        q: &Vector3<T>,
        tolerances: &Tolerances<T>,
    ) -> (T, bool) {
        rotation_to_point(axis, p, q, tolerances)
    }
}

/// t with |p + t v − q| = d for a unit direction v: a slide to a distance,
/// and how far inside its reach the distance is: the discriminant over the
/// square of the lengths (positive with two roots, negative with none).
#[inline(always)]
pub(crate) fn slide_to_distance_with_margin<T: Real>(
    direction: &Vector3<T>,
    p: &Vector3<T>,
    q: &Vector3<T>,
    distance: T,
    tolerances: &Tolerances<T>,
) -> (Roots<T>, T) {
    let offset = p - q;
    let half_b = direction.dot(&offset);
    let discriminant = half_b * half_b - (offset.norm_squared() - distance * distance);
    let scale = offset.norm().max(distance);
    let margin = discriminant / (scale * scale);
    if discriminant < T::zero() {
        return (Roots::one(-half_b, false), margin);
    }
    let root = discriminant.sqrt();
    (
        Roots::pair(-half_b, root, root > tolerances.singular * scale),
        margin,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::Lcg;

    fn unit(rng: &mut Lcg) -> Vector3<f64> {
        Vector3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        )
        .normalize()
    }

    fn vector(rng: &mut Lcg) -> Vector3<f64> {
        Vector3::new(
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
        )
    }

    fn tol() -> Tolerances<f64> {
        Tolerances::of_scalar()
    }

    #[test]
    fn rotate_is_rodrigues_against_so3_exp() {
        let mut rng = Lcg::new(1);
        for _ in 0..100 {
            let (k, p, angle) = (unit(&mut rng), vector(&mut rng), rng.uniform(-4.0, 4.0));
            let expected = crate::geometry::so3::so3_exp(&(k * angle)) * p;
            assert!((rotate(&k, angle, &p) - expected).norm() < 1e-14);
        }
    }

    #[test]
    fn subproblem_1_recovers_the_angle_of_a_rotated_point() {
        let mut rng = Lcg::new(2);
        for _ in 0..1000 {
            let (k, p, angle) = (unit(&mut rng), vector(&mut rng), rng.uniform(-3.1, 3.1));
            let q = rotate(&k, angle, &p);
            let (found, exact) = rotation_to_point(&k, &p, &q, &tol());
            assert!(exact);
            assert!((rotate(&k, found, &p) - q).norm() < 1e-12);
            assert!((found - angle).abs() < 1e-9, "{found} vs {angle}");
        }
        // Off the circle: least squares, the angle of the projections.
        let (found, exact) = rotation_to_point(
            &Vector3::z(),
            &Vector3::x(),
            &Vector3::new(0.0, 2.0, 0.5),
            &tol(),
        );
        assert!(!exact);
        assert!((found - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }

    #[test]
    fn subproblem_2_finds_both_pairs_of_a_generated_problem() {
        let mut rng = Lcg::new(3);
        for _ in 0..1000 {
            let (k1, k2, p) = (unit(&mut rng), unit(&mut rng), vector(&mut rng));
            let (a1, a2) = (rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1));
            let q = rotate(&k1, a1, &rotate(&k2, a2, &p));
            let (pairs, count, exact) = two_rotations(&k1, &k2, &p, &q, &tol());
            assert_eq!(count, 2);
            if !exact {
                continue; // within the singular tolerance of a double root
            }
            for (first, second, _) in &pairs[..count] {
                let reached = rotate(&k1, *first, &rotate(&k2, *second, &p));
                assert!((reached - q).norm() < 1e-10, "{}", (reached - q).norm());
            }
            let found = pairs
                .iter()
                .any(|(f, s, _)| wrapped(f - a1).abs() < 1e-8 && wrapped(s - a2).abs() < 1e-8);
            assert!(found, "the generating pair is not among {pairs:?}");
        }
    }

    fn wrapped(angle: f64) -> f64 {
        let turn = 2.0 * core::f64::consts::PI;
        angle - turn * (angle / turn).round()
    }

    #[test]
    fn subproblem_3_reaches_the_distance_with_both_roots() {
        let mut rng = Lcg::new(4);
        for _ in 0..1000 {
            let (k, p, q, angle) = (
                unit(&mut rng),
                vector(&mut rng),
                vector(&mut rng),
                rng.uniform(-3.1, 3.1),
            );
            let distance = (rotate(&k, angle, &p) - q).norm();
            let roots = rotation_to_distance(&k, &p, &q, distance, &tol());
            assert_eq!(roots.count, 2);
            for (root, _) in roots.iter() {
                let reached = (rotate(&k, root, &p) - q).norm();
                assert!((reached - distance).abs() < 1e-9, "{reached} vs {distance}");
            }
            assert!(roots.iter().any(|(r, _)| wrapped(r - angle).abs() < 1e-6));
        }
        // Out of reach: the closest root, flagged.
        let roots =
            rotation_to_distance(&Vector3::z(), &Vector3::x(), &Vector3::zeros(), 3.0, &tol());
        assert_eq!((roots.count, roots.exact), (1, false));
    }

    #[test]
    fn subproblem_4_reaches_the_height_with_both_roots() {
        let mut rng = Lcg::new(5);
        for _ in 0..1000 {
            let (k, p, d, angle) = (
                unit(&mut rng),
                vector(&mut rng),
                unit(&mut rng),
                rng.uniform(-3.1, 3.1),
            );
            let height = d.dot(&rotate(&k, angle, &p));
            let roots = rotation_to_height(&k, &p, &d, height, &tol());
            assert_eq!(roots.count, 2);
            for (root, _) in roots.iter() {
                assert!((d.dot(&rotate(&k, root, &p)) - height).abs() < 1e-10);
            }
            assert!(roots.iter().any(|(r, _)| wrapped(r - angle).abs() < 1e-6));
        }
        let roots = rotation_to_height(&Vector3::z(), &Vector3::x(), &Vector3::x(), 2.0, &tol());
        assert_eq!((roots.count, roots.exact, roots.values[0]), (1, false, 0.0));
    }

    #[test]
    fn the_slide_reaches_the_distance_with_both_roots() {
        let mut rng = Lcg::new(6);
        for _ in 0..1000 {
            let (v, p, q, t) = (
                unit(&mut rng),
                vector(&mut rng),
                vector(&mut rng),
                rng.uniform(-2.0, 2.0),
            );
            let distance = (p + v * t - q).norm();
            let (roots, _) = slide_to_distance_with_margin(&v, &p, &q, distance, &tol());
            for (root, _) in roots.iter() {
                assert!(((p + v * root - q).norm() - distance).abs() < 1e-10);
            }
            assert!(roots.iter().any(|(r, _)| (r - t).abs() < 1e-6));
        }
    }

    #[test]
    fn a_double_root_is_flagged() {
        // The elbow stretched: the point on the circle farthest from q.
        let roots = rotation_to_distance(
            &Vector3::z(),
            &Vector3::x(),
            &-Vector3::x(),
            2.0 - 1e-13,
            &tol(),
        );
        assert!(!roots.exact);
        let roots = rotation_to_distance(&Vector3::z(), &Vector3::x(), &-Vector3::x(), 1.5, &tol());
        assert!(roots.exact);
    }
}
