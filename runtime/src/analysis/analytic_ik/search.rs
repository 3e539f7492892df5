//! The 1D-search class, for 6-joint chains with no closed form whose axes 5
//! and 6 meet at the wrist point p56 while joints 1 to 3 place a point in
//! closed form (axes 1 and 2 meeting, or axes 2 and 3 parallel) and joint 4
//! moves p56 off its axis: IK-Geo's `two_intersecting` idea, with the
//! position of joints 1 to 3 in closed form.
//!
//! For each θ4, p56 turned by joint 4 must reach g p56 (g = g_d g0⁻¹):
//! joints 1 to 3 place it as the spherical-wrist class places its wrist
//! centre (subproblems 3 and 2, or 4, 3 and 1: the class's own shoulder
//! solvers, a single root in both of its slots), up to four positions.
//! What is left is the rotation R5 R6 = (R1 R2 R3 R4)ᵀ R, which exists
//! exactly when the alignment error
//!
//! e(θ4) = ω5 · (R1 R2 R3 R4)ᵀ R ω6 − ω5 · ω6
//!
//! is zero (R5ᵀ keeps ω5, R6 keeps ω6). Each of the four positions (a root
//! of each subproblem, the least-squares root where a subproblem has one)
//! gives a function of θ4 continuous over the turn; its zeros are
//! bracketed by sampling θ4 at [`SAMPLES`] points (sign changes between
//! neighbours), refined by false position (Illinois) to a bracket of 1e-14
//! rad, and a local minimum of |e| near zero between samples (a double
//! root, where two solutions merge) is refined by golden sections and kept
//! as least squares. Then θ5 and θ6 by subproblem 1 each.
//!
//! Each position is exact only where its subproblems reach (a window of
//! θ4, often a few samples wide: joint 3 off the shoulder by a few
//! centimetres moves p56 little), and at a window's edge its two elbow
//! roots merge and the errors change like the square root of the distance
//! to the edge. So each position also carries a margin (the least of its
//! subproblems' margins, `1 − |cos|` or a discriminant: continuous in θ4,
//! positive exactly where it reaches). Where a position's exactness changes
//! between samples, the edge is found by false position on the margin and
//! sampled densely beside it; where three samples of one exactness have the
//! margin at the middle one at an extreme that may cross zero within a
//! sample (judged by twice its steps to the neighbours), golden sections on
//! the margin look for a window (or a gap) narrower than a sample, whose
//! edges are then treated the same, or for the near-tangency (margin near
//! zero, errors changing fast), sampled densely on both sides.
//!
//! A solution is exact when every subproblem was (the subproblems'
//! tolerances), |e| ≤ [`ALIGNMENT_TOLERANCE`] and the pose reached is the
//! target within [`POSE_TOLERANCE`] (relative to the target's distance from
//! the base, at least 1). A root whose pose misses by more than
//! [`LEAST_SQUARES_REACH`] is dropped: a target out of reach gets no
//! solution from the search, or only least-squares ones.
//!
//! Next to a window's edge, two roots of a position may lie in the first
//! sample interval inside the window: no sign change between the samples,
//! and the sample on the edge's side is of the other exactness, so the test
//! of a dip (three samples of one sign) does not see them. Where |e| at the
//! edge's reachable sample is below its value at the next sample and may
//! dip to zero before it (within twice its step), the least |e| between
//! them is found by golden sections (stopped once the parabola through the
//! three least points keeps above half the least found), and a dip through
//! zero gives both roots.
//!
//! The dense samples beside an edge are searched for dips too (a sample
//! nearer zero than its two neighbours of its sign: two roots closer than
//! those samples), and the first interval inside a window is searched
//! whenever |e| at the edge's sample is below [`EDGE_DIP`], whatever its
//! rise (the errors there change like the square root of the distance to
//! the edge, so two roots may leave both samples of one sign far from
//! zero).
//!
//! Completeness: what a search can still miss is two or three zeros of one
//! position's function within one sample interval of each other whose dip
//! is not seen (|e| at the samples around them above the tests' bounds).
//! Such roots are nearly merged, next to a singularity, where the slope of
//! e at them goes to zero with the least singular value of the six
//! joints' Jacobian: a root found with |de/dθ4| below [`FLAT_ROOT`], or a
//! least-squares solution kept (a double root), marks the set
//! [`near_singularity`](IkSolutions::near_singularity). Measured on the
//! offset Panda (1000 configurations within the limits for each of seeds
//! 606, 1, 2, 3): the sources missed are 1, 1, 0 and 0 (2, 4, 1, 5 before
//! stop 34, 1, 4, 0, 2 before stop 35), both at σ_min below 2e-6 (a double
//! root kept as least squares 6 mrad away; three roots all but merged),
//! and both sets are marked; of the 3045 configurations with σ_min above
//! 0.01, 2 are marked (each with a least-squares solution); of the 21
//! below 1e-4, 15 (all 4 below 1e-5).

use nalgebra::{Matrix3, Vector3};

use crate::analysis::analytic_ik::classes::{
    intersecting_shoulder, meeting_point, move_point, parallel_shoulder, Shoulder, Slots,
};
use crate::analysis::analytic_ik::kernels::solvable;
use crate::analysis::analytic_ik::solutions::{wrap, Branch, HeldJoint, IkSolutions};
use crate::analysis::analytic_ik::subproblems::{rotate, rotation_to_point, Tolerances};
use crate::chain::joint::{Joint, JointKind};
use crate::geometry::se3::Se3;
use crate::scalar::real::{constant, is_double_precision, Real};

/// Samples of the searched angle over a turn.
pub const SAMPLES: usize = 256;

/// The largest alignment error |e| of an exact solution (f64; 1e-5 for f32).
pub const ALIGNMENT_TOLERANCE: f64 = 1e-10;

/// The largest pose error of an exact solution (the largest entry of the
/// difference of the homogeneous matrices, relative to max(1, |target
/// translation|); f64, 1e-4 for f32).
pub const POSE_TOLERANCE: f64 = 1e-9;

/// The largest pose error of a least-squares solution kept (as
/// [`POSE_TOLERANCE`]; f64, 1e-2 for f32).
pub const LEAST_SQUARES_REACH: f64 = 1e-5;

/// The tolerance `f64` or its `f32` counterpart.
pub(crate) fn of_scalar<T: Real>(double: f64, single: f64) -> T {
    constant(if is_double_precision::<T>() {
        double
    } else {
        single
    })
}

/// Two (angle, value) pairs, the lesser angle first.
fn ordered<T: Real>(a: (T, T), b: (T, T)) -> ((T, T), (T, T)) {
    if a.0 < b.0 {
        (a, b)
    } else {
        (b, a)
    }
}

/// One of the four positions of joints 1 to 3 at a θ4.
#[derive(Clone, Copy, Debug)]
struct Position<T> {
    theta: [T; 3],
    exact: bool,
    shoulder: i8,
    elbow: i8,
    error: T,
    /// How far inside the reach of its subproblems (the least of their
    /// margins): positive where they are exact, continuous in θ4.
    margin: T,
}

impl<T: Real> Position<T> {
    fn blank() -> Self {
        Self {
            theta: [T::zero(); 3],
            exact: false,
            shoulder: 0,
            elbow: 0,
            error: T::zero(),
            margin: -T::one(),
        }
    }
}

fn is_revolute<T: Real>(joint: &Joint<T>) -> bool {
    matches!(joint.kind, JointKind::Revolute)
}

/// A direction turned by the joint (unchanged by a slide).
pub(crate) fn turn<T: Real>(joint: &Joint<T>, theta: T, v: &Vector3<T>) -> Vector3<T> {
    if is_revolute(joint) {
        rotate(&joint.axis, theta, v)
    } else {
        *v
    }
}

/// The problem of one target: the chain's joints and what the target fixes.
struct Search<'a, T: Real> {
    joints: &'a [Joint<T>; 6],
    shoulder: Shoulder,
    /// Where axes 1 and 2 meet (intersecting) or q2 (parallel).
    centre: Vector3<T>,
    wrist_point: Vector3<T>,
    /// g p56: where the wrist point must go.
    target_point: Vector3<T>,
    /// R ω6: where axis 6 must point.
    target_axis: Vector3<T>,
    /// R, the rotation of g.
    rotation: Matrix3<T>,
    /// ω5 · ω6.
    alignment: T,
    tolerances: Tolerances<T>,
}

impl<T: Real> Search<'_, T> {
    /// The alignment error of joints 1 to 3 at `theta` and joint 4 at θ4.
    fn alignment_error(&self, theta: &[T; 3], theta4: T) -> T {
        let [j1, j2, j3, j4, j5, _] = self.joints;
        // (R1 R2 R3 R4)ᵀ R ω6, one joint at a time from the base.
        let mut v = self.target_axis;
        for (joint, angle) in [j1, j2, j3].into_iter().zip(*theta) {
            v = turn(joint, -angle, &v);
        }
        j5.axis.dot(&turn(j4, -theta4, &v)) - self.alignment
    }

    /// The four positions at θ4 (slot 2 · elbow + shoulder), each with its
    /// alignment error.
    fn positions(&self, theta4: T) -> [Position<T>; 4] {
        self.slots(theta4, [true; 4])
    }

    /// Position `k` at θ4 alone (the subproblems of the others skipped).
    fn position(&self, theta4: T, k: usize) -> Position<T> {
        self.slots(theta4, core::array::from_fn(|j| j == k))[k]
    }

    /// The `wanted` positions at θ4 (the others blank).
    fn slots(&self, theta4: T, wanted: [bool; 4]) -> [Position<T>; 4] {
        let wrist = move_point(&self.joints[3], theta4, &self.wrist_point);
        let mut positions = [Position::blank(); 4];
        let mut put = |slot: usize, theta: [T; 3], exact: bool, branch: (i8, i8), margin: T| {
            let error = self.alignment_error(&theta, theta4);
            positions[slot] = Position {
                theta,
                exact,
                shoulder: branch.0,
                elbow: branch.1,
                error,
                margin,
            };
        };
        let (joints, target, slots) = (self.joints, &self.target_point, Slots::wanted(wanted));
        let tolerances = &self.tolerances;
        match self.shoulder {
            Shoulder::Intersecting => intersecting_shoulder(
                joints,
                &self.centre,
                &wrist,
                target,
                slots,
                tolerances,
                &mut put,
            ),
            Shoulder::ParallelElbow => {
                parallel_shoulder(joints, &wrist, target, slots, tolerances, &mut put)
            }
        }
        positions
    }

    /// The error of slot `k` at θ4.
    fn error(&self, theta4: T, k: usize) -> T {
        self.position(theta4, k).error
    }

    /// The completed solution of slot `k` at θ4 (θ5 and θ6 by subproblem
    /// 1), and the slope of the error there (de/dθ4, by a forward
    /// difference).
    fn complete(&self, theta4: T, k: usize) -> (([T; 6], bool, Branch), T) {
        let position = self.position(theta4, k);
        let [j1, j2, j3, j4, j5, j6] = self.joints;
        let [theta1, theta2, theta3] = position.theta;
        let angles = [theta1, theta2, theta3, theta4];
        // v = (R1 R2 R3 R4)ᵀ R ω6 = R5 ω6; w = Rᵀ R1 R2 R3 R4 ω5 = R6ᵀ ω5.
        let mut v = self.target_axis;
        for (joint, angle) in [j1, j2, j3, j4].into_iter().zip(angles) {
            v = turn(joint, -angle, &v);
        }
        let mut w = j5.axis;
        for (joint, angle) in [j4, j3, j2, j1].into_iter().zip(angles.into_iter().rev()) {
            w = turn(joint, angle, &w);
        }
        let (theta5, exact5) = rotation_to_point(&j5.axis, &j6.axis, &v, &self.tolerances);
        let w = self.rotation.tr_mul(&w);
        let (theta6, exact6) = rotation_to_point(&j6.axis, &w, &j5.axis, &self.tolerances);
        let tolerance = of_scalar(ALIGNMENT_TOLERANCE, 1e-5);
        let exact = position.exact && position.error.abs() <= tolerance && exact5 && exact6;
        let h: T = of_scalar(1e-7, 1e-3);
        let slope = (self.error(theta4 + h, k) - position.error) / h;
        let branch = Branch {
            shoulder: position.shoulder,
            elbow: position.elbow,
            wrist: if slope > T::zero() { 1 } else { -1 },
        };
        let solution = (
            [theta1, theta2, theta3, theta4, theta5, theta6],
            exact,
            branch,
        );
        (solution, slope)
    }

    /// A zero of slot `k`'s error in [a, b], where the signs differ:
    /// false position with the Illinois step, to a bracket of 1e-14.
    fn refine(&self, k: usize, mut a: T, mut fa: T, mut b: T, mut fb: T) -> T {
        let width: T = of_scalar(1e-14, 1e-6);
        let half: T = constant(0.5);
        let mut side = 0i8;
        for _ in 0..64 {
            if (b - a).abs() <= width {
                break;
            }
            let mut c = (a * fb - b * fa) / (fb - fa);
            if !(c > a && c < b) {
                c = (a + b) * half;
            }
            let fc = self.error(c, k);
            if fc == T::zero() {
                return c;
            }
            if (fc > T::zero()) == (fb > T::zero()) {
                b = c;
                fb = fc;
                if side == 1 {
                    fa *= half;
                }
                side = 1;
            } else {
                a = c;
                fa = fc;
                if side == -1 {
                    fb *= half;
                }
                side = -1;
            }
        }
        if fa.abs() < fb.abs() {
            a
        } else {
            b
        }
    }

    /// The roots between a reach boundary of slot `k` (where a
    /// subproblem's two roots merge and the errors change like the square
    /// root of the distance to it) and the reachable one of two angles
    /// (`reachable`, and `other` beyond the boundary, each with slot `k`'s
    /// margin there): the boundary by false position on the margin (the
    /// Illinois step), keeping slot `k` exact at one end, to 2⁻²⁴ of the
    /// bracket, then [`Search::fanned`] from it.
    fn near_boundary(
        &self,
        k: usize,
        reachable: (T, T),
        other: (T, T),
        beyond: Option<(T, &[Position<T>; 4])>,
        add: &mut dyn FnMut(T, usize, bool),
    ) {
        let half: T = constant(0.5);
        let end = reachable.0;
        let ((mut inside, mut m_in), (mut outside, mut m_out)) = (reachable, other);
        let width = (outside - inside).abs() * constant(1.0 / (1u32 << 24) as f64);
        let mut side = 0i8;
        for _ in 0..24 {
            if (outside - inside).abs() <= width {
                break;
            }
            let mut c = inside - m_in * (outside - inside) / (m_out - m_in);
            let between = (c - inside) * (outside - c) > T::zero();
            if !between {
                c = (inside + outside) * half;
            }
            let position = self.position(c, k);
            if position.exact {
                (inside, m_in) = (c, position.margin);
                if side == 1 {
                    m_out *= half;
                }
                side = 1;
            } else {
                (outside, m_out) = (c, position.margin);
                if side == -1 {
                    m_in *= half;
                }
                side = -1;
            }
        }
        self.fanned(inside, end, add);
        // A pair of roots in the sample interval after `end` (inside the
        // window) shows no sign change, and the dip of |e| between them
        // has no neighbour of its exactness on the boundary's side for
        // [`sampled_roots`]' test: where |e| at `end` is below its value
        // at the next sample and may dip to zero before it (by twice its
        // step), the least |e| between them by golden sections.
        if let Some((next, further)) = beyond {
            let ends = self.positions(end);
            let two: T = constant(2.0);
            // Every slot of the same subproblems (the same margin) as `k`.
            for j in (0..4).filter(|&j| ends[j].margin == ends[k].margin) {
                let (f_end, f_next) = (ends[j].error, further[j].error);
                let (low, high) = (f_end.abs(), f_next.abs());
                let dips = (f_end > T::zero()) == (f_next > T::zero())
                    && (low < high && low <= two * (high - low) || low < constant(EDGE_DIP));
                if !(ends[j].exact && further[j].exact && dips) {
                    continue;
                }
                self.dip(j, (end, f_end), (next, f_next), add);
            }
        }
    }

    /// The roots between `from` and `end`, sampled at [`BOUNDARY_SAMPLES`]
    /// points spaced as the squares of 0, 1/n, ..., 1 (dense at `from`,
    /// where the errors change fastest): each sign change refined, and each
    /// sample nearer zero than its two neighbours of its sign (two roots
    /// closer than the samples) a [`Search::dip`] between them.
    fn fanned(&self, from: T, end: T, add: &mut dyn FnMut(T, usize, bool)) {
        let n: T = constant(BOUNDARY_SAMPLES as f64);
        let at: [T; BOUNDARY_SAMPLES + 1] = core::array::from_fn(|j| {
            let s: T = constant::<T>(j as f64) / n;
            from + (end - from) * s * s
        });
        let errors = at.map(|x| self.positions(x).map(|p| p.error));
        // Slot k of neighbouring samples at once: an index loop reads plainest.
        #[allow(clippy::needless_range_loop)]
        for k in 0..4 {
            for j in 0..BOUNDARY_SAMPLES {
                let (fa, fb) = (errors[j][k], errors[j + 1][k]);
                if fa != T::zero() && fb != T::zero() && (fa > T::zero()) != (fb > T::zero()) {
                    let ((a, fa), (b, fb)) = ordered((at[j], fa), (at[j + 1], fb));
                    add(self.refine(k, a, fa, b, fb), k, true);
                }
            }
            for j in 1..BOUNDARY_SAMPLES {
                let (before, now, after) = (errors[j - 1][k], errors[j][k], errors[j + 1][k]);
                let sign = if now > T::zero() { T::one() } else { -T::one() };
                if sign * before > T::zero()
                    && sign * after > T::zero()
                    && sign * now < sign * before
                    && sign * now <= sign * after
                {
                    self.dip(k, (at[j - 1], before), (at[j + 1], after), add);
                }
            }
        }
    }

    /// The roots of slot `k` in a dip of |e| between `a` and `b` (each with
    /// its error there, both of one sign): the least |e| between them by
    /// [`Search::least`]; a root either side of it where it crosses zero,
    /// a double root (not simple: two solutions merged, kept as least
    /// squares) where it comes within [`ALIGNMENT_TOLERANCE`].
    fn dip(&self, k: usize, a: (T, T), b: (T, T), add: &mut dyn FnMut(T, usize, bool)) {
        let ((a, fa), (b, fb)) = ordered(a, b);
        let sign = if fa > T::zero() { T::one() } else { -T::one() };
        let (x, value) = self.least(k, sign, a, sign * fa, b, sign * fb);
        if value <= T::zero() {
            let fx = sign * value;
            add(self.refine(k, a, fa, x, fx), k, true);
            add(self.refine(k, x, fx, b, fb), k, true);
        } else if value <= of_scalar(ALIGNMENT_TOLERANCE, 1e-5) {
            add(x, k, false);
        }
    }

    /// The largest `sign` · margin of slot `k` in [a, b] by golden
    /// sections, stopped early at a position `stop` accepts: where, and
    /// the position there.
    fn extreme_margin(
        &self,
        k: usize,
        sign: T,
        a: T,
        b: T,
        stop: &dyn Fn(&Position<T>) -> bool,
    ) -> (T, Position<T>) {
        golden(
            (a, b),
            of_scalar(1e-10, 1e-5),
            usize::MAX,
            |x| self.position(x, k),
            |p| -(sign * p.margin),
            stop,
        )
    }

    /// The roots of the four positions' errors sampled at [`SAMPLES`]
    /// points over the turn (`errors[i]` at `at(i)`, a step apart): each
    /// sign change refined, and each sample nearer zero than both its
    /// neighbours, all three of one sign and within [`DIP`] of zero, a
    /// [`Search::dip`] between the neighbours.
    fn sampled(
        &self,
        errors: &[[T; 4]; SAMPLES],
        at: &dyn Fn(usize) -> T,
        add: &mut dyn FnMut(T, usize, bool),
    ) {
        let step = at(1) - at(0);
        // Slot k of three samples at once: an index loop reads plainest.
        #[allow(clippy::needless_range_loop)]
        for k in 0..4 {
            for i in 0..SAMPLES {
                let before = errors[(i + SAMPLES - 1) % SAMPLES][k];
                let now = errors[i][k];
                let after = errors[(i + 1) % SAMPLES][k];
                let (a, b) = (at(i), at(i) + step);
                if now == T::zero() {
                    add(a, k, true);
                } else if after != T::zero() && (now > T::zero()) != (after > T::zero()) {
                    add(self.refine(k, a, now, b, after), k, true);
                } else if now.abs() <= before.abs()
                    && now.abs() <= after.abs()
                    && now.abs() < constant(DIP)
                    && (before > T::zero()) == (now > T::zero())
                    && (after > T::zero()) == (now > T::zero())
                {
                    self.dip(k, (a - step, before), (b, after), add);
                }
            }
        }
    }

    /// The least `sign` · e of slot `k` in [a, b] (golden sections; `fa`
    /// and `fb` its values at the ends), and where: stopped where it is at
    /// most zero, or where the parabola through the three least points
    /// found keeps its least value above half the least found (the dip does
    /// not reach zero).
    ///
    /// Its loop is not [`golden`]'s: the parabola's stop reads the values
    /// at the bracket's ends, which this caller has (the samples) and
    /// [`Search::extreme_margin`] has not (carrying them in `golden` would
    /// cost that two more positions a call, or a placeholder value); both
    /// narrow the bracket by [`Sections::cut`].
    fn least(&self, k: usize, sign: T, a: T, mut fa: T, b: T, mut fb: T) -> (T, T) {
        let half: T = constant(0.5);
        let value = |x: T| sign * self.error(x, k);
        let mut sections = Sections::new((a, b), &value);
        for iteration in 0..40 {
            let Sections { a, c, d, b, .. } = sections;
            let (fc, fd) = (sections.vc, sections.vd);
            if fc <= T::zero() || fd <= T::zero() {
                break;
            }
            // The parabola through the least point and its neighbours.
            let ((x0, f0), (x1, f1), (x2, f2)) = if fc < fd {
                ((a, fa), (c, fc), (d, fd))
            } else {
                ((c, fc), (d, fd), (b, fb))
            };
            let (s0, s2) = ((f1 - f0) / (x1 - x0), (f2 - f1) / (x2 - x1));
            let curvature = (s2 - s0) / (x2 - x0);
            if iteration >= PARABOLA_AFTER && curvature > T::zero() {
                let slope = s0 + curvature * (x1 - x0);
                let lowest = f1 - slope * slope / (constant::<T>(4.0) * curvature);
                if lowest > f1 * half {
                    break;
                }
            }
            let left = fc < fd;
            let end = sections.cut(left, &value);
            if left {
                fb = end;
            } else {
                fa = end;
            }
        }
        if sections.vc < sections.vd {
            (sections.c, sections.vc)
        } else {
            (sections.d, sections.vd)
        }
    }
}

/// The least `key` of `value` on [a, b] by golden sections: at most
/// `steps` of them, stopped once the bracket is `width` or narrower or a
/// point is `done`. Of the last two points, the one `done` (the right one
/// when both are), otherwise the one with the lesser key (the right one
/// on a tie): where, and its value.
fn golden<T: Real, V>(
    bracket: (T, T),
    width: T,
    steps: usize,
    value: impl Fn(T) -> V,
    key: impl Fn(&V) -> T,
    done: impl Fn(&V) -> bool,
) -> (T, V) {
    let mut sections = Sections::new(bracket, &value);
    for _ in 0..steps {
        let (vc, vd) = (&sections.vc, &sections.vd);
        if sections.b - sections.a <= width || done(vc) || done(vd) {
            break;
        }
        let left = key(vc) < key(vd);
        sections.cut(left, &value);
    }
    let Sections { c, d, vc, vd, .. } = sections;
    let right = if done(&vc) == done(&vd) {
        key(&vd) <= key(&vc)
    } else {
        done(&vd)
    };
    if right {
        (d, vd)
    } else {
        (c, vc)
    }
}

/// A bracket [a, b] narrowed by golden sections: its inner points c < d,
/// each (1 − φ⁻¹)(b − a) from an end, and their values (the one section
/// step of [`golden`] and [`Search::least`]).
struct Sections<T, V> {
    a: T,
    c: T,
    d: T,
    b: T,
    vc: V,
    vd: V,
}

impl<T: Real, V> Sections<T, V> {
    /// φ⁻¹, the golden ratio's inverse.
    const RATIO: f64 = 0.618_033_988_749_894_9;

    /// The bracket [a, b] and its inner points' values.
    fn new((a, b): (T, T), value: &impl Fn(T) -> V) -> Self {
        let ratio: T = constant(Self::RATIO);
        let c = b - (b - a) * ratio;
        let d = a + (b - a) * ratio;
        let (vc, vd) = (value(c), value(d));
        Self { a, c, d, b, vc, vd }
    }

    /// One section: the bracket cut to [a, d] if `left` (c the better
    /// point, d the new end), else to [c, b]; the new inner point's value
    /// by `value`. Returns the value of the inner point that became an end.
    fn cut(&mut self, left: bool, value: &impl Fn(T) -> V) -> V {
        let ratio: T = constant(Self::RATIO);
        if left {
            self.b = self.d;
            self.d = self.c;
            self.c = self.b - (self.b - self.a) * ratio;
            let inner = core::mem::replace(&mut self.vc, value(self.c));
            core::mem::replace(&mut self.vd, inner)
        } else {
            self.a = self.c;
            self.c = self.d;
            self.d = self.a + (self.b - self.a) * ratio;
            let inner = core::mem::replace(&mut self.vd, value(self.d));
            core::mem::replace(&mut self.vc, inner)
        }
    }
}

/// Golden-section steps of a dip of |e| after which the parabola through
/// its three least points may stop it (the bracket is then 0.3% of the
/// first, where the dip is near enough a parabola).
const PARABOLA_AFTER: usize = 12;

/// The largest |e| of a sample at which [`Search::sampled`] looks for a
/// dip between its neighbours.
const DIP: f64 = 0.05;

/// The largest |e| of the reachable sample next to a window's edge at
/// which [`Search::near_boundary`] looks for a dip towards the next sample
/// whatever their difference: next to the edge the errors change like the
/// square root of the distance to it, so two roots in that first interval
/// may leave both samples of one sign and far apart from zero.
const EDGE_DIP: f64 = 0.1;

/// Below this slope |de/dθ4| at a root the search marks its set
/// [`near_singularity`](IkSolutions::near_singularity): where two or three
/// roots merge the slope goes to zero (the six joints' Jacobian is
/// singular there), and roots that close may lie within one sample and be
/// missed. Measured on the offset Panda (4000 configurations within the
/// limits): no source whose least singular value is above 0.01 has a root
/// this flat (the least slope there 0.012), and the one source missed with
/// exact roots found beside it (σ 1.8e-6, a triple root) has 0.0027.
const FLAT_ROOT: f64 = 0.01;

/// Samples between a reach boundary and the sample next to it.
pub const BOUNDARY_SAMPLES: usize = 8;

/// The largest entry of the difference of two poses' homogeneous matrices,
/// relative to max(1, |target translation|).
pub(crate) fn pose_error<T: Real>(reached: &Se3<T>, target: &Se3<T>) -> T {
    let scale = T::one().max(target.translation.norm());
    let rotation = (reached.rotation - target.rotation).amax();
    let translation = (reached.translation - target.translation).amax() / scale;
    rotation.max(translation)
}

/// The pose of six joints at θ: exp(ξ1 θ1) ⋯ exp(ξ6 θ6) g0.
pub(crate) fn pose_of<T: Real>(
    joints: &[Joint<T>; 6],
    home_pose: &Se3<T>,
    theta: &[T; 6],
) -> Se3<T> {
    let mut pose = *home_pose;
    for (joint, angle) in joints.iter().zip(theta).rev() {
        pose = joint.exp(*angle).compose(&pose);
    }
    pose
}

/// Whether two solutions are one (revolute angles modulo 2π).
pub(crate) fn same_solution<T: Real>(a: &[T; 6], b: &[T; 6], revolute: &[bool; 6]) -> bool {
    let apart: T = of_scalar(1e-8, 1e-3);
    (0..6).all(|i| {
        let d = if revolute[i] {
            wrap(a[i] - b[i])
        } else {
            a[i] - b[i]
        };
        d.abs() <= apart
    })
}

/// Adds a found solution to the set: checked against the target through
/// the joints' exponentials (exact only within [`POSE_TOLERANCE`], dropped
/// beyond [`LEAST_SQUARES_REACH`]) and against the solutions already found.
pub(crate) fn add_checked<T: Real>(
    solutions: &mut IkSolutions<T, 6>,
    joints: &[Joint<T>; 6],
    home_pose: &Se3<T>,
    target: &Se3<T>,
    (theta, exact, branch): ([T; 6], bool, Branch),
) {
    let error = pose_error(&pose_of(joints, home_pose, &theta), target);
    // NaN included: only a pose within reach is kept.
    let within = error <= of_scalar(LEAST_SQUARES_REACH, 1e-2);
    if !within {
        return;
    }
    let exact = exact && error <= of_scalar(POSE_TOLERANCE, 1e-4);
    let revolute = solutions.revolute_joints();
    let mut wrapped = theta;
    for (value, r) in wrapped.iter_mut().zip(&revolute) {
        if *r {
            *value = wrap(*value);
        }
    }
    if let Some(i) = (0..solutions.len())
        .find(|&i| same_solution(&solutions.entries()[i].theta, &wrapped, &revolute))
    {
        if !exact || solutions.entries()[i].exact {
            return;
        }
        solutions.remove(i);
    }
    if !exact {
        // Within reach but not exact: two roots merged (or nearly).
        solutions.mark_near_singularity();
    }
    solutions.push(wrapped, exact, branch);
}

/// Every solution of a 6-joint chain with axes 5 and 6 meeting and joints 1
/// to 3 placing a point in closed form (`shoulder`), for the tool pose
/// `target`: the θ4 roots of the alignment error (the module docs), each
/// completed by subproblems. Exact solutions first; up to 16.
///
/// # Example
///
/// ```
/// use screwgen::__private::{two_intersecting_search, Shoulder};
/// use screwgen::nalgebra::{Matrix3, Vector3};
/// use screwgen::{Chain, Joint, PoeChain, Se3};
///
/// // Axes 1 and 2 meet, axes 5 and 6 meet, nothing else: no closed form.
/// let joints = [
///     Joint::revolute(Vector3::z(), Vector3::zeros()),
///     Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 0.3)),
///     Joint::revolute(Vector3::z(), Vector3::new(0.05, 0.0, 0.0)),
///     Joint::revolute(-Vector3::y(), Vector3::new(0.1, 0.0, 0.6)),
///     Joint::revolute(Vector3::z(), Vector3::new(0.05, 0.0, 0.0)),
///     Joint::revolute(-Vector3::y(), Vector3::new(0.05, 0.0, 1.0)),
/// ];
/// let home = Se3::from_parts(Matrix3::identity(), Vector3::new(0.1, 0.0, 1.1));
/// let theta: [f64; 6] = [0.3, -0.5, 0.9, 1.2, -0.7, 0.4];
/// let target = PoeChain::new(joints, home).unwrap().forward_kinematics(&theta);
/// let solutions = two_intersecting_search(&joints, &home, &target, Shoulder::Intersecting);
/// assert!(solutions.iter().any(|s| s.iter().zip(&theta).all(|(a, b)| (a - b).abs() < 1e-8)));
/// ```
pub fn two_intersecting_search<T: Real>(
    joints: &[Joint<T>; 6],
    home_pose: &Se3<T>,
    target: &Se3<T>,
    shoulder: Shoulder,
) -> IkSolutions<T, 6> {
    let revolute = core::array::from_fn(|i| !matches!(joints[i].kind, JointKind::Prismatic));
    let mut solutions = IkSolutions::empty(revolute);
    if !solvable(target, &None) {
        return solutions;
    }
    let [j1, j2, _, _, j5, j6] = joints;
    let g = target.compose(&home_pose.inverse());
    let wrist_point = meeting_point(j5, j6);
    let search = Search {
        joints,
        shoulder,
        centre: match shoulder {
            Shoulder::Intersecting => meeting_point(j1, j2),
            Shoulder::ParallelElbow => j2.point,
        },
        wrist_point,
        target_point: g.rotation * wrist_point + g.translation,
        target_axis: g.rotation * j6.axis,
        rotation: g.rotation,
        alignment: j5.axis.dot(&j6.axis),
        tolerances: Tolerances::of_scalar(),
    };
    let step: T = constant(core::f64::consts::TAU / SAMPLES as f64);
    let at = |i: usize| -T::pi() + step * constant(i as f64);
    let samples: [[Position<T>; 4]; SAMPLES] = core::array::from_fn(|i| search.positions(at(i)));
    let errors = samples.map(|positions| positions.map(|p| p.error));
    let mut add = |theta4: T, k: usize, simple: bool| {
        let ((theta, exact, branch), slope) = search.complete(theta4, k);
        if exact && simple && slope.abs() < constant(FLAT_ROOT) {
            solutions.mark_near_singularity();
        }
        let found = (theta, exact && simple, branch);
        add_checked(&mut solutions, joints, home_pose, target, found);
    };
    let two: T = constant(2.0);
    for i in 0..SAMPLES {
        let before = &samples[(i + SAMPLES - 1) % SAMPLES];
        let (now, after) = (&samples[i], &samples[(i + 1) % SAMPLES]);
        for k in 0..4 {
            // A slot with the margins of an earlier one at these samples
            // comes from the same subproblems: its boundaries are those.
            let same = |j: usize| {
                [before, now, after]
                    .iter()
                    .all(|s| s[j].margin == s[k].margin && s[j].exact == s[k].exact)
            };
            if (0..k).any(same) {
                continue;
            }
            let (here, next) = ((at(i), now[k].margin), (at(i) + step, after[k].margin));
            if now[k].exact != after[k].exact {
                // The sample after the reachable one, away from the edge.
                let (reachable, other, beyond) = if now[k].exact {
                    (here, next, (at(i) - step, before))
                } else {
                    (
                        next,
                        here,
                        (at(i) + two * step, &samples[(i + 2) % SAMPLES]),
                    )
                };
                search.near_boundary(k, reachable, other, Some(beyond), &mut add);
                continue;
            }
            // Between three samples of one exactness, the margin at the
            // middle one an extreme that, by twice the larger of its steps
            // to the neighbours, may cross zero: a window of reach (or a
            // gap) narrower than the samples, or a near-tangency where the
            // errors change faster than the samples follow.
            let (m0, m1, m2) = (before[k].margin, now[k].margin, after[k].margin);
            let exact = now[k].exact;
            if before[k].exact != exact || after[k].exact != exact {
                continue;
            }
            let sign = if exact { -T::one() } else { T::one() };
            let (d0, d2) = (sign * (m1 - m0), sign * (m1 - m2));
            let rise = if d0 > d2 { d0 } else { d2 };
            if d0 < T::zero() || d2 < T::zero() || sign * m1 + two * rise <= T::zero() {
                continue;
            }
            let (a, b) = (at(i) - step, at(i) + step);
            let (x, position) = search.extreme_margin(k, sign, a, b, &|p| p.exact != exact);
            if position.exact != exact {
                let (a, b, x) = ((a, m0), (b, m2), (x, position.margin));
                let ((a, xa), (b, xb)) = if exact {
                    ((a, x), (b, x))
                } else {
                    ((x, a), (x, b))
                };
                search.near_boundary(k, a, xa, None, &mut add);
                search.near_boundary(k, b, xb, None, &mut add);
            } else if exact {
                search.fanned(x, a, &mut add);
                search.fanned(x, b, &mut add);
            }
        }
    }
    search.sampled(&errors, &at, &mut add);
    solutions
}

/// The solutions of six joints with the `held` value inserted at its place
/// (N = 6 without one, N = 7 with one), order, flags and branches kept.
///
/// # Example
///
/// ```
/// use screwgen::__private::{held_solutions, two_intersecting_search, HeldJoint, Shoulder};
/// use screwgen::nalgebra::{Matrix3, Vector3};
/// use screwgen::{Chain, Joint, PoeChain, Se3};
///
/// let joints = [
///     Joint::revolute(Vector3::z(), Vector3::zeros()),
///     Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 0.3)),
///     Joint::revolute(Vector3::z(), Vector3::new(0.05, 0.0, 0.0)),
///     Joint::revolute(-Vector3::y(), Vector3::new(0.1, 0.0, 0.6)),
///     Joint::revolute(Vector3::z(), Vector3::new(0.05, 0.0, 0.0)),
///     Joint::revolute(-Vector3::y(), Vector3::new(0.05, 0.0, 1.0)),
/// ];
/// let home = Se3::from_parts(Matrix3::identity(), Vector3::new(0.1, 0.0, 1.1));
/// let target = PoeChain::new(joints, home).unwrap().forward_kinematics(&[0.2; 6]);
/// let six = two_intersecting_search(&joints, &home, &target, Shoulder::Intersecting);
/// let seven = held_solutions::<f64, 7>(&six, &Some(HeldJoint::new(6, 0.5, true)));
/// assert_eq!(seven.len(), six.len());
/// assert!(seven.iter().all(|s| s[6] == 0.5));
/// ```
pub fn held_solutions<T: Real, const N: usize>(
    solutions: &IkSolutions<T, 6>,
    held: &Option<HeldJoint<T>>,
) -> IkSolutions<T, N> {
    let mut set = IkSolutions::empty_holding(solutions.revolute_joints(), held);
    for entry in solutions.entries() {
        set.push_holding(entry.theta, entry.exact, entry.branch, held);
    }
    set.keep_mark(solutions);
    set
}
