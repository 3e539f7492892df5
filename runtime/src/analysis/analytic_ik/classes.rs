//! The closed-form solvers of the chain classes, written once over the
//! joints' screw data. The derive calls the straight-line kernels of
//! [`kernels`](super::kernels) instead (the same decomposition over
//! precomputed constants); these stay as the independent implementation the
//! tests compare them with. The spherical wrist's two shoulder solvers also
//! place the 1D search's wrist point ([`search`](super::search)).
//!
//! With g = g_d g0⁻¹ = exp(ξ_1 θ_1) ... exp(ξ_6 θ_6), each class splits g
//! into subproblems:
//!
//! - [`three_parallel`]: axes 2, 3, 4 parallel, axes 5 and 6 meeting at
//!   p56 (the UR family). Joint 1 from ω2 · exp(−ξ_1 θ_1) g p56 = ω2 · p56
//!   (subproblem 4), joint 5 from ω2 · R1ᵀ R ω6 = ω2 · R5 ω6 (subproblem 4),
//!   joint 6 from R6 Rᵀ R1 ω2 = R5ᵀ ω2 (subproblem 1), then θ2 + θ3 + θ4
//!   from the rotation left and joints 3 and 2 from a point of axis 4
//!   (subproblems 3 and 1).
//! - [`spherical_wrist`]: axes 4, 5, 6 meeting at the wrist centre p_w, so
//!   exp(ξ_1 θ_1) exp(ξ_2 θ_2) exp(ξ_3 θ_3) p_w = g p_w: with axes 1 and 2
//!   meeting at p12, joint 3 from the distance |g p_w − p12| (subproblem 3,
//!   or a slide for a prismatic joint 3) and joints 1, 2 from subproblem 2;
//!   with axes 2 and 3 parallel, joint 1 from the height along ω2
//!   (subproblem 4), joint 3 from the distance to axis 2 (subproblem 3),
//!   joint 2 from subproblem 1. The wrist: R4 R5 ω6 = (R1 R2 R3)ᵀ R ω6
//!   (subproblem 2), then joint 6 (subproblem 1).

use nalgebra::{Matrix3, Vector3};

use crate::analysis::analytic_ik::solutions::{Branch, IkSolutions};
use crate::analysis::analytic_ik::subproblems::{
    rotate, rotation_to_distance, rotation_to_distance_with_margin, rotation_to_height,
    rotation_to_height_with_margin, rotation_to_point, slide_to_distance_with_margin,
    two_rotations, two_rotations_with_margin, Roots, Tolerances,
};
use crate::chain::joint::{Joint, JointKind};
use crate::geometry::se3::Se3;
use crate::geometry::so3::so3_hat;
use crate::scalar::real::Real;

/// How the first three joints of a spherical-wrist arm place the wrist centre.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shoulder {
    /// Axes 1 and 2 meet; joint 3 is revolute or prismatic.
    Intersecting,
    /// Axes 2 and 3 are parallel (joint 1 is not parallel to them).
    ParallelElbow,
}

fn is_revolute<T: Real>(joint: &Joint<T>) -> bool {
    matches!(joint.kind, JointKind::Revolute)
}

/// The rotation of a joint by θ (the identity for a prismatic joint).
fn rotation<T: Real>(joint: &Joint<T>, theta: T) -> Matrix3<T> {
    if is_revolute(joint) {
        axis_rotation(&joint.axis, theta)
    } else {
        Matrix3::identity()
    }
}

/// The rotation by θ about the unit `axis`: I + sin θ ω̂ + (1 − cos θ) ω̂².
fn axis_rotation<T: Real>(axis: &Vector3<T>, theta: T) -> Matrix3<T> {
    let (sin, cos) = theta.sin_cos_of();
    let hat = so3_hat(axis);
    Matrix3::identity() + hat * sin + hat * hat * (T::one() - cos)
}

/// exp(ξ θ) applied to a point.
pub(super) fn move_point<T: Real>(joint: &Joint<T>, theta: T, point: &Vector3<T>) -> Vector3<T> {
    if is_revolute(joint) {
        joint.point + rotate(&joint.axis, theta, &(point - joint.point))
    } else {
        point + joint.axis * theta
    }
}

/// The point where two (meeting) axes come closest: the midpoint of their
/// common perpendicular.
pub(super) fn meeting_point<T: Real>(first: &Joint<T>, second: &Joint<T>) -> Vector3<T> {
    let (u, v, w) = (first.axis, second.axis, first.point - second.point);
    let (b, d, e) = (u.dot(&v), u.dot(&w), v.dot(&w));
    let denominator = T::one() - b * b;
    let s = (b * e - d) / denominator;
    let t = (e - b * d) / denominator;
    let two = T::one() + T::one();
    (first.point + u * s + second.point + v * t) / two
}

/// A unit vector perpendicular to the unit `axis`.
pub(super) fn perpendicular_to<T: Real>(axis: &Vector3<T>) -> Vector3<T> {
    let (x, y, z) = (axis.x.abs(), axis.y.abs(), axis.z.abs());
    let other = if x <= y && x <= z {
        Vector3::x()
    } else if y <= z {
        Vector3::y()
    } else {
        Vector3::z()
    };
    axis.cross(&other).normalize()
}

/// θ1 placing `point` (which joints 2, 3, ... turn about axes parallel to
/// `direction`) at `target`: ω2 · exp(−ξ1 θ1) target = ω2 · point
/// (subproblem 4 in −θ1), and the subproblem's margin.
#[inline]
fn shoulder_roots<T: Real>(
    first: &Joint<T>,
    direction: &Vector3<T>,
    point: &Vector3<T>,
    target: &Vector3<T>,
    tolerances: &Tolerances<T>,
) -> (Roots<T>, T) {
    let (mut roots, margin) = rotation_to_height_with_margin(
        &first.axis,
        &(target - first.point),
        direction,
        direction.dot(&(point - first.point)),
        tolerances,
    );
    roots.values = roots.values.map(|value| -value);
    (roots, margin)
}

/// Up to two (θ4, θ5, θ6, branch) triples, how many, and whether exact.
type WristTriples<T> = ([(T, T, T, i8); 2], usize, bool);

/// The wrist angles (θ4, θ5, θ6) for the rotation `wrist` = R4 R5 R6 of
/// three axes through one point: up to two triples.
fn wrist_angles<T: Real>(
    joints: &[Joint<T>; 6],
    wrist: &Matrix3<T>,
    tolerances: &Tolerances<T>,
) -> WristTriples<T> {
    let (axis4, axis5, axis6) = (joints[3].axis, joints[4].axis, joints[5].axis);
    let (pairs, count, mut exact) =
        two_rotations(&axis4, &axis5, &axis6, &(wrist * axis6), tolerances);
    let probe = perpendicular_to(&axis6);
    let mut triples = [(T::zero(), T::zero(), T::zero(), 0i8); 2];
    for (slot, (theta4, theta5, branch)) in triples.iter_mut().zip(&pairs[..count]) {
        let rest =
            (axis_rotation(&axis4, *theta4) * axis_rotation(&axis5, *theta5)).transpose() * wrist;
        let (theta6, exact6) = rotation_to_point(&axis6, &probe, &(rest * probe), tolerances);
        exact &= exact6;
        *slot = (*theta4, *theta5, theta6, *branch);
    }
    (triples, count, exact)
}

/// The closed form of a 6-joint arm with axes 2, 3, 4 parallel and axes 5
/// and 6 meeting (all revolute): up to 8 solutions.
#[inline]
pub fn three_parallel<T: Real>(
    joints: &[Joint<T>; 6],
    home_pose: &Se3<T>,
    target: &Se3<T>,
) -> IkSolutions<T, 6> {
    let tolerances = Tolerances::of_scalar();
    let mut solutions = IkSolutions::empty([true; 6]);
    let g = target.compose(&home_pose.inverse());
    let [j1, j2, j3, j4, j5, j6] = joints;
    let direction = j2.axis;
    let sign3 = direction.dot(&j3.axis).signum();
    let sign4 = direction.dot(&j4.axis).signum();
    let wrist_point = meeting_point(j5, j6);
    let target_point = g.rotation * wrist_point + g.translation;
    let (shoulders, _) = shoulder_roots(j1, &direction, &wrist_point, &target_point, &tolerances);
    for (theta1, shoulder) in shoulders.iter() {
        let rotation1 = rotation(j1, theta1);
        let reduced = rotation1.transpose() * g.rotation;
        let wrists = rotation_to_height(
            &j5.axis,
            &j6.axis,
            &direction,
            direction.dot(&(reduced * j6.axis)),
            &tolerances,
        );
        for (theta5, wrist) in wrists.iter() {
            let rotation5 = rotation(j5, theta5);
            let (theta6, exact6) = rotation_to_point(
                &j6.axis,
                &(g.rotation.transpose() * rotation1 * direction),
                &(rotation5.transpose() * direction),
                &tolerances,
            );
            let rotation6 = rotation(j6, theta6);
            let rotation234 = reduced * rotation6.transpose() * rotation5.transpose();
            let probe = perpendicular_to(&direction);
            let (theta234, exact234) =
                rotation_to_point(&direction, &probe, &(rotation234 * probe), &tolerances);
            // A point of axis 4 where exp(ξ2 θ2) exp(ξ3 θ3) puts it.
            // exp(−ξ θ) x = q + Rᵀ (x − q), with the rotations at hand.
            let back5 = j5.point + rotation5.transpose() * (j4.point - j5.point);
            let back6 = j6.point + rotation6.transpose() * (back5 - j6.point);
            let placed =
                j1.point + rotation1.transpose() * (g.rotation * back6 + g.translation - j1.point);
            let elbows = rotation_to_distance(
                &j3.axis,
                &(j4.point - j3.point),
                &(j2.point - j3.point),
                (placed - j2.point).norm(),
                &tolerances,
            );
            for (theta3, elbow) in elbows.iter() {
                let moved = move_point(j3, theta3, &j4.point);
                let (theta2, exact2) = rotation_to_point(
                    &j2.axis,
                    &(moved - j2.point),
                    &(placed - j2.point),
                    &tolerances,
                );
                let theta4 = sign4 * (theta234 - theta2 - sign3 * theta3);
                let exact =
                    shoulders.exact && wrists.exact && exact6 && exact234 && elbows.exact && exact2;
                solutions.push(
                    [theta1, theta2, theta3, theta4, theta5, theta6],
                    exact,
                    Branch {
                        shoulder,
                        elbow,
                        wrist,
                    },
                );
            }
        }
    }
    solutions
}

/// The closed form of a 6-joint arm with a spherical wrist (axes 4, 5, 6
/// meeting, revolute) placed by the `shoulder` joints 1 to 3: up to 8
/// solutions.
#[inline]
pub fn spherical_wrist<T: Real>(
    joints: &[Joint<T>; 6],
    home_pose: &Se3<T>,
    target: &Se3<T>,
    shoulder: Shoulder,
) -> IkSolutions<T, 6> {
    let tolerances = Tolerances::of_scalar();
    let revolute = [0, 1, 2, 3, 4, 5].map(|i| is_revolute(&joints[i]));
    let mut solutions = IkSolutions::empty(revolute);
    let g = target.compose(&home_pose.inverse());
    let [j1, j2, j3, ..] = joints;
    let wrist_point = meeting_point(&joints[3], &joints[4]);
    let target_point = g.rotation * wrist_point + g.translation;
    let mut positions = [(T::zero(), T::zero(), T::zero(), false, 0i8, 0i8); 4];
    let mut count = 0;
    let mut put = |_: usize, theta: [T; 3], exact: bool, branch: (i8, i8), _: T| {
        positions[count] = (theta[0], theta[1], theta[2], exact, branch.0, branch.1);
        count += 1;
    };
    let (point, target, slots) = (&wrist_point, &target_point, Slots::DISTINCT);
    match shoulder {
        Shoulder::Intersecting => {
            let centre = meeting_point(j1, j2);
            intersecting_shoulder(joints, &centre, point, target, slots, &tolerances, &mut put)
        }
        Shoulder::ParallelElbow => {
            parallel_shoulder(joints, point, target, slots, &tolerances, &mut put)
        }
    }
    for (theta1, theta2, theta3, position_exact, shoulder, elbow) in &positions[..count] {
        let arm = rotation(j1, *theta1) * rotation(j2, *theta2) * rotation(j3, *theta3);
        let wrist = arm.transpose() * g.rotation;
        let (triples, triple_count, wrist_exact) = wrist_angles(joints, &wrist, &tolerances);
        for (theta4, theta5, theta6, wrist_branch) in &triples[..triple_count] {
            solutions.push(
                [*theta1, *theta2, *theta3, *theta4, *theta5, *theta6],
                *position_exact && wrist_exact,
                Branch {
                    shoulder: *shoulder,
                    elbow: *elbow,
                    wrist: *wrist_branch,
                },
            );
        }
    }
    solutions
}

/// Which placements of the wrist centre a shoulder solver hands on: of the
/// four slots 2 · elbow root + shoulder root, the `wanted` ones; with
/// `every`, a subproblem's single root fills both of its slots (the 1D
/// search's four functions of θ4), else it is handed on once (the closed
/// form's distinct solutions, in the order of the roots).
#[derive(Clone, Copy, Debug)]
pub(super) struct Slots {
    wanted: [bool; 4],
    every: bool,
}

impl Slots {
    /// Each distinct placement once.
    pub(super) const DISTINCT: Self = Self {
        wanted: [true; 4],
        every: false,
    };

    /// The `wanted` slots, each filled.
    #[inline(always)]
    pub(super) fn wanted(wanted: [bool; 4]) -> Self {
        Self {
            wanted,
            every: true,
        }
    }

    /// How many of a subproblem's `count` roots to take.
    #[inline(always)]
    fn roots(self, count: usize) -> usize {
        if self.every {
            2
        } else {
            count
        }
    }

    /// Whether slot `k` is wanted.
    #[inline(always)]
    fn wants(self, k: usize) -> bool {
        self.wanted[k]
    }
}

/// Root `index` (0 or 1) of a subproblem and its branch sign; the one root
/// for both when there is one.
#[inline(always)]
fn root<T: Real>(roots: &Roots<T>, index: usize) -> (T, i8) {
    if roots.count == 2 {
        (roots.values[index], [1, -1][index])
    } else {
        (roots.values[0], 0)
    }
}

/// The lesser of two margins.
#[inline(always)]
fn lesser<T: Real>(a: T, b: T) -> T {
    if a < b {
        a
    } else {
        b
    }
}

/// The placements of the wrist centre from `wrist` (where joints 1 to 3
/// find it at zero) to `target` by a shoulder whose axes 1 and 2 meet at
/// `centre`: θ3 from the distance of the target from the centre (a turn or
/// a slide), then θ1 and θ2 by subproblem 2, the elbow's roots outer. Each
/// goes to `put` with its slot (2 · elbow root + shoulder root), θ1 to θ3,
/// whether exact, its (shoulder, elbow) branch signs and its margin (the
/// lesser of its subproblems' margins: positive where they reach,
/// continuous in the data). The closed form and the 1D search share it.
#[inline]
pub(super) fn intersecting_shoulder<T: Real>(
    joints: &[Joint<T>; 6],
    centre: &Vector3<T>,
    wrist: &Vector3<T>,
    target: &Vector3<T>,
    slots: Slots,
    tolerances: &Tolerances<T>,
    put: &mut impl FnMut(usize, [T; 3], bool, (i8, i8), T),
) {
    let [j1, j2, j3, ..] = joints;
    let reach = target - centre;
    let distance = reach.norm();
    let (elbows, elbow_margin) = if is_revolute(j3) {
        let (p, c) = (wrist - j3.point, centre - j3.point);
        rotation_to_distance_with_margin(&j3.axis, &p, &c, distance, tolerances)
    } else {
        slide_to_distance_with_margin(&j3.axis, wrist, centre, distance, tolerances)
    };
    let wants = |e: usize| slots.wants(2 * e) || slots.wants(2 * e + 1);
    for e in (0..slots.roots(elbows.count)).filter(|&e| wants(e)) {
        let (theta3, elbow) = root(&elbows, e);
        let moved = move_point(j3, theta3, wrist) - centre;
        let (pairs, count, exact, shoulder_margin) =
            two_rotations_with_margin(&j1.axis, &j2.axis, &moved, &reach, tolerances);
        let margin = lesser(elbow_margin, shoulder_margin);
        for s in (0..slots.roots(count)).filter(|s| slots.wants(2 * e + s)) {
            let (theta1, theta2, shoulder) = pairs[s.min(count - 1)];
            let exact = exact && elbows.exact;
            let theta = [theta1, theta2, theta3];
            put(2 * e + s, theta, exact, (shoulder, elbow), margin);
        }
    }
}

/// The placements of the wrist centre from `wrist` to `target` by a
/// shoulder whose axes 2 and 3 are parallel: θ1 from the height along ω2
/// (subproblem 4), θ3 from the distance to axis 2 (subproblem 3), θ2 by
/// subproblem 1, the shoulder's roots outer; each to `put` as
/// [`intersecting_shoulder`]'s.
#[inline]
pub(super) fn parallel_shoulder<T: Real>(
    joints: &[Joint<T>; 6],
    wrist: &Vector3<T>,
    target: &Vector3<T>,
    slots: Slots,
    tolerances: &Tolerances<T>,
    put: &mut impl FnMut(usize, [T; 3], bool, (i8, i8), T),
) {
    let [j1, j2, j3, ..] = joints;
    let direction = j2.axis;
    let (shoulders, shoulder_margin) = shoulder_roots(j1, &direction, wrist, target, tolerances);
    let wants = |s: usize| slots.wants(s) || slots.wants(2 + s);
    for s in (0..slots.roots(shoulders.count)).filter(|&s| wants(s)) {
        let (theta1, shoulder) = root(&shoulders, s);
        let placed = move_point(j1, -theta1, target);
        let (elbows, elbow_margin) = rotation_to_distance_with_margin(
            &j3.axis,
            &(wrist - j3.point),
            &(j2.point - j3.point),
            (placed - j2.point).norm(),
            tolerances,
        );
        for e in (0..slots.roots(elbows.count)).filter(|e| slots.wants(2 * e + s)) {
            let (theta3, elbow) = root(&elbows, e);
            let moved = move_point(j3, theta3, wrist);
            let (p, q) = (moved - j2.point, placed - j2.point);
            let (theta2, exact2) = rotation_to_point(&j2.axis, &p, &q, tolerances);
            let exact = shoulders.exact && elbows.exact && exact2;
            let margin = lesser(shoulder_margin, elbow_margin);
            let theta = [theta1, theta2, theta3];
            put(2 * e + s, theta, exact, (shoulder, elbow), margin);
        }
    }
}

/// The joints and home pose of a 7-joint chain with joint `index` held at
/// `value`: the six others, those after it moved by exp(ξ_index value)
/// (their twists conjugated by it), and g0 moved likewise.
pub fn holding_joint<T: Real>(
    joints: &[Joint<T>; 7],
    home_pose: &Se3<T>,
    index: usize,
    value: T,
) -> ([Joint<T>; 6], Se3<T>) {
    let held = &joints[index];
    let motion = held.exp(value);
    let mut reduced = [joints[0]; 6];
    for (slot, joint) in reduced
        .iter_mut()
        .zip(joints.iter().enumerate().filter(|(i, _)| *i != index))
    {
        let (position, joint) = joint;
        *slot = if position > index {
            Joint {
                axis: motion.rotation * joint.axis,
                point: motion.rotation * joint.point + motion.translation,
                ..*joint
            }
        } else {
            *joint
        };
    }
    (reduced, motion.compose(home_pose))
}

/// The solutions of a 7-joint chain with joint `index` held at `value`.
pub fn with_held_joint<T: Real>(
    solutions: &IkSolutions<T, 6>,
    joints: &[Joint<T>; 7],
    index: usize,
    value: T,
) -> IkSolutions<T, 7> {
    solutions.with_held_joint(index, value, is_revolute(&joints[index]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::chain_trait::Chain;
    use crate::chain::serial::poe::PoeChain;
    use crate::test_util::Lcg;

    fn ur5() -> ([Joint<f64>; 6], Se3<f64>) {
        let (d1, a2, a3, d4, d5, d6) = (0.089159, 0.425, 0.39225, 0.10915, 0.09465, 0.0823);
        let y = -Vector3::y();
        let joints = [
            Joint::revolute(Vector3::z(), Vector3::zeros()),
            Joint::revolute(y, Vector3::new(0.0, 0.0, d1)),
            Joint::revolute(y, Vector3::new(-a2, 0.0, d1)),
            Joint::revolute(y, Vector3::new(-a2 - a3, 0.0, d1)),
            Joint::revolute(-Vector3::z(), Vector3::new(-a2 - a3, -d4, 0.0)),
            Joint::revolute(y, Vector3::new(-a2 - a3, 0.0, d1 - d5)),
        ];
        let rotation = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0);
        let home = Se3::from_parts(rotation, Vector3::new(-a2 - a3, -d4 - d6, d1 - d5));
        (joints, home)
    }

    fn stanford(l0: f64, l1: f64) -> ([Joint<f64>; 6], Se3<f64>) {
        let wrist = Vector3::new(0.0, l1, l0);
        let joints = [
            Joint::revolute(Vector3::z(), Vector3::new(0.0, 0.0, l0)),
            Joint::revolute(-Vector3::x(), Vector3::new(0.0, 0.0, l0)),
            Joint::prismatic(Vector3::y()),
            Joint::revolute(Vector3::z(), wrist),
            Joint::revolute(-Vector3::x(), wrist),
            Joint::revolute(Vector3::y(), wrist),
        ];
        (joints, Se3::from_parts(Matrix3::identity(), wrist))
    }

    fn check<F>(
        joints: [Joint<f64>; 6],
        home: Se3<f64>,
        solve: F,
        revolute: [bool; 6],
    ) -> [usize; 17]
    where
        F: Fn(&Se3<f64>) -> IkSolutions<f64, 6>,
    {
        let chain = PoeChain::new(joints, home).unwrap();
        let mut rng = Lcg::new(11);
        let mut counts = [0; 17];
        for _ in 0..500 {
            let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let target = chain.forward_kinematics(&theta);
            let solutions = solve(&target);
            counts[solutions.exact_count()] += 1;
            for entry in solutions.entries().iter().filter(|e| e.exact) {
                let solution = &entry.theta;
                let reached = chain.forward_kinematics(solution);
                let error = (reached.to_homogeneous() - target.to_homogeneous()).amax();
                assert!(error < 1e-10, "{theta:?} -> {solution:?}: {error}");
            }
            let found = solutions.iter().any(|s| {
                s.iter().zip(&theta).zip(&revolute).all(|((a, b), r)| {
                    let d = if *r {
                        super::super::solutions::wrap(a - b)
                    } else {
                        a - b
                    };
                    d.abs() < 1e-8
                })
            });
            assert!(found, "{theta:?} not among {solutions:?}");
        }
        counts
    }

    #[test]
    fn the_ur5_has_eight_solutions_that_reach_the_target() {
        let (joints, home) = ur5();
        let counts = check(
            joints,
            home,
            |t| three_parallel(&joints, &home, t),
            [true; 6],
        );
        // 8 where every branch reaches; fewer (in pairs) where the elbow of
        // the other shoulder or wrist branch cannot reach.
        assert!(counts[8] > 350, "{counts:?}");
        assert!(
            counts.iter().skip(1).step_by(2).all(|&c| c == 0),
            "{counts:?}"
        );
    }

    #[test]
    fn the_stanford_arm_has_eight_solutions_that_reach_the_target() {
        let (joints, home) = stanford(1.0, 0.5);
        let revolute = [true, true, false, true, true, true];
        let counts = check(
            joints,
            home,
            |t| spherical_wrist(&joints, &home, t, Shoulder::Intersecting),
            revolute,
        );
        // The boom reaches every distance (both signs of l1 + θ3).
        assert_eq!(counts[8], 500);
    }
}
