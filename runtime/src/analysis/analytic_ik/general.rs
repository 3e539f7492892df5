//! The 2D-search class, for 6-joint revolute chains with no closed form and
//! none of the pairs the 1D search needs: IK-Geo's `gen_six_dof` idea (search
//! θ1 and θ2, solve the rest by subproblems), with the three-joint position
//! problem solved in closed form here.
//!
//! With θ1 and θ2 given, a point p on axis 6 (off axis 5) must go to
//! t = exp(−ξ2θ2) exp(−ξ1θ1) g p (g = g_d g0⁻¹), so exp(ξ4θ4) x(θ5) = y(θ3)
//! with x(θ5) = exp(ξ5θ5) p and y(θ3) = exp(−ξ3θ3) t: two circles. Turning
//! about axis 4 keeps the height along ω4 and the distance from a point q4
//! on it, so
//!
//! ω4 · (y − q4) = ω4 · (x − q4),  |y − q4|² = |x − q4|²,
//!
//! two equations linear in (cos θ3, sin θ3) and (cos θ5, sin θ5). When the
//! θ5 part is invertible (axes 4 and 5 neither parallel nor meeting) it
//! gives (cos θ5, sin θ5) as an affine function of (cos θ3, sin θ3), and
//! cos² θ5 + sin² θ5 = 1 is a trigonometric polynomial of degree 2 in θ3:
//! a quartic in tan(θ3/2), up to four roots (solved by Ferrari and polished
//! by Newton). Where the θ5 part is ill-conditioned (axes 4 and 5 near
//! meeting or parallel: its normalised determinant below 0.1, 2e-4 on a
//! UR5 with tilted axes) the affine map amplifies every error of θ3, so at
//! each (θ1, θ2) whose θ3 part is better conditioned that part is inverted
//! instead: (cos θ3, sin θ3) affine in (cos θ5, sin θ5), a quartic in
//! tan(θ5/2). When the θ5 part is singular (normalised determinant ≤ 1e-9)
//! one combination of the two equations holds θ3
//! alone and the other θ5 (each a cos + b sin = c, two roots). θ4 then by
//! subproblem 1. What is left is the orientation: R5ᵀ R4ᵀ ⋯ R1ᵀ R ω6 must be
//! ω6 (R6 keeps ω6), two conditions; its components along two directions
//! ⊥ ω6 are the residual F(θ1, θ2) of each of the (up to four) branches.
//!
//! The search. The grid: every branch at each point of a [`GRID`] ×
//! [`GRID`] grid over the torus of (θ1, θ2), and where the quartic has a
//! complex pair, its real part (where two branches are about to appear),
//! with its error |R5ᵀ ⋯ R1ᵀ R ω6 − ω6| (plus, for a complex pair, how far
//! the two equations are from holding). Starts, each (θ1, θ2, θ3, θ5):
//!
//! - each branch's minima of the error over its eight neighbours (the
//!   branch there the nearest in (cos, sin) of θ3 and θ5);
//! - in each cell whose four corners carry the branch (matched the same
//!   way, the far corner to the turns extrapolated), the roots of the
//!   residual interpolated bilinearly (two solutions in one cell each get
//!   a start);
//! - every branch near a double root of the quartic, and every complex
//!   pair's real part next to real branches: where branches appear or
//!   merge (a fold of the branches over (θ1, θ2)), the minima say little;
//! - where the θ5 part is ill-conditioned, instead of the complex pairs'
//!   real parts (poor starts there: the normalised affine map of a
//!   complex root): each grid edge along which the number of real
//!   branches changes and a branch at an end has an error ≤ 0.5 is
//!   bisected [`FOLD_BISECTIONS`] times towards the fold, and the two
//!   nearest branches at the last point with them (their mean) are a
//!   start. Near a fold the branches move fast (as the square root of the
//!   distance to it): a solution less than a cell from the fold has no
//!   grid point on its side close enough.
//!
//! From each start, Newton steps on four equations in the four unknowns
//! (θ1, θ2, θ3, θ5): the two of joints 3 to 5 above and the residual (θ4
//! by subproblem 1 from θ3, θ5), with their Jacobian by the chain rule and
//! a halving line search; a run still off by [`SLOW`] after [`SLOW_AFTER`]
//! steps is given up. In these unknowns a fold is a regular point (no
//! branch to follow: θ3 moves freely), so the search does not lose a
//! solution where its branch appears, vanishes or merges with another.
//! From each minimum a second run, with the root the first found deflated
//! (its equations multiplied by 1 + 1/|x − r|², so that r repels), finds a
//! second solution the same minimum stands for. Then θ6 by subproblem 1
//! and the pose checked through the joints' exponentials.
//!
//! A solution is exact when its four equations hold to
//! [`EQUATION_TOLERANCE`], subproblem 1 is exact for θ4 and θ6 and the
//! pose reached is the target within
//! [`POSE_TOLERANCE`](super::search::POSE_TOLERANCE); a root whose pose
//! misses by more than
//! [`LEAST_SQUARES_REACH`](super::search::LEAST_SQUARES_REACH) is dropped,
//! and a least-squares one within 1e-4 (every joint) of an exact one is the
//! same solution, unpolished, and dropped too.
//!
//! Completeness: a search of a grid, not a proof. A solution is found when
//! a start lies in its basin of Newton's convergence; basins are about a
//! grid cell (2π / [`GRID`]) wide or more except where the four equations
//! are near-singular: at a singular configuration of the arm (two
//! solutions merge; one of them may be returned for both), and next to a
//! fold (the starts above). Measured (scratch runs of 2000 random
//! configurations anywhere on each of the three general arms of the robots
//! suite, the suite's seeds; CI runs 300): every source found except at
//! singular configurations (least singular value of the body Jacobian
//! below 1e-3: one on the random arm, σ 3.0e-4; two on the large one,
//! σ 6.7e-4 and 7.4e-5, two solutions 4e-3 and 6e-4 apart). Before the
//! θ3-part inversion and the fold bisection the skewed UR5 missed six of
//! 2000 that are not singular (σ 8.7e-3 to 8.4e-2): four had their
//! branches' θ5 spoilt by the ill-conditioned θ5 part, two lay next to a
//! fold (one 0.08 of a cell from it).
//!
//! Where two solutions merge the four equations' Jacobian is singular at
//! them, so a root found where it is ill-conditioned (|det J| over the
//! product of its columns' lengths below [`ILL_CONDITIONED`]), or a
//! least-squares solution kept, marks the set
//! [`near_singularity`](IkSolutions::near_singularity). In the same 6000
//! configurations the three sources missed are all marked; marked are all
//! 9 below σ_min 1e-4, 34 of 69 between 1e-4 and 1e-3, 23 of 591 between
//! 1e-3 and 1e-2 and 4 of the 5331 above 0.01 (on the skewed UR5, whose θ5
//! part is ill-conditioned everywhere).

use nalgebra::{Matrix2, Matrix3, Matrix4, Vector2, Vector3, Vector4};

use crate::analysis::analytic_ik::kernels::{solvable, turn};
use crate::analysis::analytic_ik::search::{add_checked, of_scalar};
use crate::analysis::analytic_ik::solutions::{wrap, Branch, IkSolutions, MAX_SOLUTIONS};
use crate::analysis::analytic_ik::subproblems::Tolerances;
use crate::chain::joint::{Joint, JointKind};
use crate::geometry::se3::Se3;
use crate::scalar::real::{constant, Real};

/// Samples of each searched angle over a turn.
pub const GRID: usize = 32;

/// Newton steps from a grid minimum at most.
const NEWTON_STEPS: usize = 24;

/// Newton runs from each grid minimum after the first, each with the roots
/// found from it deflated.
const DEFLATIONS: usize = 1;

/// The largest error of each of the two equations of joints 3 to 5 (scaled
/// by the chain's size) and of the residual at an exact solution (f64; 1e-5
/// for f32): Newton steps end near 1e-15 where they converge, and a root
/// with a larger error reaches its pose only to about its error.
pub const EQUATION_TOLERANCE: f64 = 1e-12;

/// The margin around a grid cell within which a root of the interpolated
/// residual counts as the cell's.
const MARGIN: f64 = 0.1;

/// How far (the squared distance of their (cos, sin) of joints 3 and 5) a
/// branch at a neighbouring grid point may be from one here to be taken
/// for the same.
const FOLLOW: f64 = 0.5;

/// Two branches at one grid point this near (as [`FOLLOW`]) are near a
/// double root of the quartic (a fold: where branches appear): each is a
/// start, not only the minima.
const NEAR_DOUBLE: f64 = 0.25;

/// Newton steps after which a run whose equations' error is still above
/// [`SLOW`] is given up (it converges in about six where it converges).
const SLOW_AFTER: usize = 8;

/// See [`SLOW_AFTER`].
const SLOW: f64 = 1e-3;

/// A Newton run that comes this near (in (θ1, θ2, θ3, θ5)) a root found
/// already stops: it would converge to it.
const KNOWN: f64 = 1e-3;

/// Below this normalised determinant of the θ5 part (axes 4 and 5 near
/// meeting or parallel), the θ3 part is inverted instead wherever its own
/// is larger (a quartic in θ5).
const REVERSE_BELOW: f64 = 0.1;

/// Bisections of a grid edge to the fold where two branches merge.
const FOLD_BISECTIONS: usize = 4;

/// A grid edge is bisected for a fold when the error of a branch at one of
/// its ends is at most this.
const FOLD_ERROR: f64 = 0.5;

/// The merging pair at a fold is a start when the error of one of them is
/// at most this.
const FOLD_START: f64 = 0.4;

/// Below this conditioning of the four equations' Jacobian at an exact
/// root (|det J| over the product of its columns' lengths, 1 for
/// orthogonal columns) the search marks its set
/// [`near_singularity`](IkSolutions::near_singularity): there two
/// solutions merge (the arm's Jacobian is singular with it), and the
/// search may return one for both. Measured on the robots suite's three
/// general arms (2000 configurations each): the three sources missed
/// (least singular values of the body Jacobian 3.0e-4, 6.7e-4, 7.4e-5)
/// have a root beside them at 3.4e-4, 1.2e-4 and 6.4e-5; of the 5331
/// configurations whose least singular value is above 0.01, the least
/// reads 7.6e-4 on the random arm and 1.5e-3 on the large one, and on the
/// skewed UR5 (whose θ5 part is ill-conditioned everywhere) 1 % read below
/// 1.9e-3.
const ILL_CONDITIONED: f64 = 5e-4;

/// A cosine and a sine.
type Turn<T> = Vector2<T>;

/// v turned back about the unit axis: by the opposite of the angle of
/// (cos, sin) (the kernels' [`turn`], Rodrigues with the coordinate-axis
/// shortcut).
#[inline(always)]
fn turn_back<T: Real>(axis: &Vector3<T>, cs: &Turn<T>, v: &Vector3<T>) -> Vector3<T> {
    turn(axis, -cs.y, cs.x, v)
}

fn angle<T: Real>(cs: &Turn<T>) -> T {
    cs.y.atan2_of(cs.x)
}

fn cos_sin<T: Real>(theta: T) -> Turn<T> {
    let (s, c) = theta.sin_cos_of();
    Turn::new(c, s)
}

/// The roots (cos θ, sin θ) of a · (cos θ, sin θ) = c: two, or the one that
/// comes closest (least squares, flagged false); none for a ≈ 0.
fn linear_roots<T: Real>(a: &Turn<T>, c: T) -> ([Turn<T>; 2], usize, bool) {
    let blank = [Turn::zeros(); 2];
    let length = a.norm();
    if length <= T::default_epsilon() * constant(1e3) * c.abs().max(T::one()) {
        return (blank, 0, false);
    }
    let direction = a / length;
    let cosine = c / length;
    if cosine.abs() >= T::one() {
        let sign = if cosine > T::zero() {
            T::one()
        } else {
            -T::one()
        };
        return (
            [direction * sign; 2],
            1,
            cosine.abs() - T::one() <= constant(1e-12),
        );
    }
    let sine = (T::one() - cosine * cosine).sqrt();
    let rotate = |s: T| {
        Turn::new(
            direction.x * cosine - direction.y * s,
            direction.y * cosine + direction.x * s,
        )
    };
    ([rotate(sine), rotate(-sine)], 2, true)
}

/// The real roots of the monic cubic m³ + a m² + b m + c, the largest.
fn largest_cubic_root<T: Real>(a: T, b: T, c: T) -> T {
    let three: T = constant(3.0);
    let nine: T = constant(9.0);
    let q = (a * a - three * b) / nine;
    let r =
        (constant::<T>(2.0) * a * a * a - nine * a * b + constant::<T>(27.0) * c) / constant(54.0);
    let third = a / three;
    let mut m = if r * r < q * q * q {
        let phi = (r / (q * q * q).sqrt()).acos();
        let sq = q.sqrt() * constant(-2.0);
        let tau: T = T::two_pi();
        let roots = [
            sq * (phi / three).cos() - third,
            sq * ((phi + tau) / three).cos() - third,
            sq * ((phi - tau) / three).cos() - third,
        ];
        roots[0].max(roots[1]).max(roots[2])
    } else {
        let big = (r.abs() + (r * r - q * q * q).sqrt()).cbrt();
        let big = if r > T::zero() { -big } else { big };
        let small = if big == T::zero() { T::zero() } else { q / big };
        big + small - third
    };
    for _ in 0..2 {
        let value = ((m + a) * m + b) * m + c;
        let slope = (three * m + constant::<T>(2.0) * a) * m + b;
        if slope != T::zero() {
            m -= value / slope;
        }
    }
    m
}

/// The roots of t⁴ + b t³ + c t² + d t + e (Ferrari), each real one
/// polished by Newton steps and flagged true; roots of a quadratic factor
/// whose discriminant is a hair below zero are kept as its double root (a
/// tangency); of a complex pair further off, the real part, flagged false
/// (where a branch is about to appear: a start for the search).
fn quartic_roots<T: Real>(b: T, c: T, d: T, e: T) -> ([(T, bool); 4], usize) {
    let mut roots = [(T::zero(), false); 4];
    let mut count = 0;
    let (two, four, eight): (T, T, T) = (constant(2.0), constant(4.0), constant(8.0));
    let shift = b / four;
    let b2 = b * b;
    let p = c - constant::<T>(0.375) * b2;
    let q = d - b * c / two + b2 * b / eight;
    let r = e - b * d / four + b2 * c / constant(16.0) - constant::<T>(3.0 / 256.0) * b2 * b2;
    let scale = T::one() + p.abs() + q.abs().sqrt() + r.abs().sqrt().sqrt();
    let slack: T = constant(1e-9);
    let push_quadratic = |bq: T, cq: T, roots: &mut [(T, bool); 4], count: &mut usize| {
        let discriminant = bq * bq - four * cq;
        let size = bq * bq + four * cq.abs();
        if discriminant >= T::zero() {
            let root = discriminant.sqrt();
            // The larger root first, the other from the product (no cancellation).
            let big = if bq > T::zero() {
                (-bq - root) / two
            } else {
                (-bq + root) / two
            };
            roots[*count] = (big, true);
            roots[*count + 1] = (
                if big != T::zero() {
                    cq / big
                } else {
                    T::zero()
                },
                true,
            );
            *count += 2;
        } else {
            roots[*count] = (-bq / two, discriminant >= -slack * size);
            *count += 1;
        }
    };
    let mut depressed = [(T::zero(), false); 4];
    let mut found = 0;
    if q.abs() <= constant::<T>(1e-12) * scale * scale * scale {
        // Biquadratic: y² = z with z² + p z + r = 0.
        let mut z = [(T::zero(), false); 4];
        let mut zc = 0;
        push_quadratic(p, r, &mut z, &mut zc);
        for &(z, real) in &z[..zc] {
            if !real {
                continue;
            }
            if z >= T::zero() {
                let y = z.sqrt();
                depressed[found] = (y, true);
                depressed[found + 1] = (-y, true);
                found += 2;
            } else {
                depressed[found] = (T::zero(), z >= -slack * scale * scale);
                found += 1;
            }
        }
    } else {
        let m = largest_cubic_root(p, p * p / four - r, -q * q / eight);
        let m = m.max(T::default_epsilon());
        let s = (two * m).sqrt();
        let half = p / two + m;
        let skew = q / (two * s);
        push_quadratic(s, half - skew, &mut depressed, &mut found);
        push_quadratic(-s, half + skew, &mut depressed, &mut found);
    }
    for &(y, real) in &depressed[..found] {
        let mut t = y - shift;
        for _ in 0..if real { 3 } else { 0 } {
            let value = (((t + b) * t + c) * t + d) * t + e;
            let slope = ((four * t + constant::<T>(3.0) * b) * t + two * c) * t + d;
            if slope == T::zero() {
                break;
            }
            let step = value / slope;
            t -= step;
            if step.abs() <= T::default_epsilon() * t.abs() {
                break;
            }
        }
        roots[count] = (t, real);
        count += 1;
    }
    (roots, count)
}

/// The roots (cos θ, sin θ) of g(θ) = c0 + c1 cos θ + c2 sin θ + c3 cos 2θ +
/// c4 sin 2θ: a quartic in tan((θ − θ0)/2), θ0 + π a quarter turn where |g|
/// is largest (the quartic's leading coefficient), so no root sits at
/// infinity; flagged as [`quartic_roots`] flags them (false: the real part
/// of a complex pair).
fn trig_roots<T: Real>(c: [T; 5]) -> ([(Turn<T>, bool); 4], usize) {
    let mut out = [(Turn::zeros(), false); 4];
    // g at 0, π/2, π, 3π/2.
    let values = [
        c[0] + c[1] + c[3],
        c[0] + c[2] - c[3],
        c[0] - c[1] + c[3],
        c[0] - c[2] - c[3],
    ];
    let mut largest = 0;
    for (i, v) in values.iter().enumerate() {
        if v.abs() > values[largest].abs() {
            largest = i;
        }
    }
    let leading = values[largest];
    if leading == T::zero() {
        return (out, 0);
    }
    // θ0 = (largest + 2) quarter turns: (cos θ0, sin θ0) and (cos 2θ0, sin 2θ0).
    let (o, one, zero) = (largest + 2, T::one(), T::zero());
    let base = [
        Turn::new(one, zero),
        Turn::new(zero, one),
        Turn::new(-one, zero),
        Turn::new(zero, -one),
    ][o % 4];
    let double = [Turn::new(one, zero), Turn::new(-one, zero)][o % 2];
    // Coefficients in φ = θ − θ0.
    let c1 = c[1] * base.x + c[2] * base.y;
    let c2 = c[2] * base.x - c[1] * base.y;
    let c3 = c[3] * double.x + c[4] * double.y;
    let c4 = c[4] * double.x - c[3] * double.y;
    let (two, four, six): (T, T, T) = (constant(2.0), constant(4.0), constant(6.0));
    let a = c[0] - c1 + c3;
    let (roots, count) = quartic_roots(
        (two * c2 - four * c4) / a,
        (two * c[0] - six * c3) / a,
        (two * c2 + four * c4) / a,
        (c[0] + c1 + c3) / a,
    );
    for (slot, &(t, real)) in out.iter_mut().zip(&roots[..count]) {
        let t2 = t * t;
        let phi = Turn::new((one - t2) / (one + t2), two * t / (one + t2));
        *slot = (
            Turn::new(
                base.x * phi.x - base.y * phi.y,
                base.y * phi.x + base.x * phi.y,
            ),
            real,
        );
    }
    (out, count)
}

/// One branch at a (θ1, θ2): the turns of joints 3, 4, 5, the residual and
/// the error, and whether its subproblems were exact.
#[derive(Clone, Copy, Debug)]
struct Wrist<T> {
    turns: [Turn<T>; 3],
    residual: Vector2<T>,
    error: T,
    exact: bool,
    /// How far from holding the two equations are (0 for a real root).
    gap: T,
}

impl<T: Real> Wrist<T> {
    fn blank() -> Self {
        Self {
            turns: [Turn::zeros(); 3],
            residual: Vector2::zeros(),
            error: T::zero(),
            exact: false,
            gap: T::zero(),
        }
    }
}

/// A branch at a grid point: (cos θ3, sin θ3), (cos θ5, sin θ5) and its error.
#[derive(Clone, Copy, Debug)]
struct Sample<T> {
    elbow: Turn<T>,
    wrist: Turn<T>,
    residual: Vector2<T>,
    error: T,
    /// How far from holding the two equations are (0 for a real root).
    gap: T,
}

impl<T: Real> Sample<T> {
    fn blank() -> Self {
        Self {
            elbow: Turn::zeros(),
            wrist: Turn::zeros(),
            residual: Vector2::zeros(),
            error: T::zero(),
            gap: T::zero(),
        }
    }

    fn of(wrist: &Wrist<T>) -> Self {
        Self {
            elbow: wrist.turns[0],
            wrist: wrist.turns[2],
            residual: wrist.residual,
            error: wrist.error + wrist.gap,
            gap: wrist.gap,
        }
    }

    fn distance(&self, other: &Self) -> T {
        (self.elbow - other.elbow).norm_squared() + (self.wrist - other.wrist).norm_squared()
    }
}

/// The circle of p's place turned back by joint 3 (y(θ3) − q4 = centre +
/// cos θ3 a + sin θ3 b) and the θ3 part and right-hand side of the two
/// equations: elbow_part (cos θ3, sin θ3) − wrist_part (cos θ5, sin θ5) =
/// rhs.
struct Reach<T: Real> {
    circle: [Vector3<T>; 3],
    elbow_part: Matrix2<T>,
    rhs: Vector2<T>,
}

/// How joints 3 to 5 are solved: the θ5 part of the two equations inverted,
/// or, when it is singular, the combination free of θ5 (`null`) and the
/// row that holds θ5 (`row`).
#[derive(Clone, Copy, Debug)]
enum Elbow<T> {
    /// The θ5 part's inverse, and its determinant over its rows' largest
    /// sizes (1 for perpendicular rows of full size).
    Inverted {
        inverse: Matrix2<T>,
        condition: T,
    },
    Singular {
        null: Vector2<T>,
        row: usize,
    },
}

/// The problem of one target.
struct General<'a, T: Real> {
    joints: &'a [Joint<T>; 6],
    /// x(θ5) = centre + cos θ5 a + sin θ5 b.
    circle: [Vector3<T>; 3],
    /// The θ5 part: rows (height, distance) of the two equations, per (cos, sin).
    wrist_part: Matrix2<T>,
    /// |centre − q4|² + |a|².
    wrist_reach: T,
    elbow: Elbow<T>,
    /// 1 / size and 1 / size² (size: the spread of the joints' points),
    /// the scales of the two equations.
    lengths: Vector2<T>,
    /// g p.
    target_point: Vector3<T>,
    /// R ω6.
    target_axis: Vector3<T>,
    /// Two unit directions ⊥ ω6.
    across: [Vector3<T>; 2],
    tolerances: Tolerances<T>,
}

impl<T: Real> General<'_, T> {
    /// p's place t and R ω6, both turned back by joints 1 and 2.
    fn turned_back(&self, first: &Turn<T>, second: &Turn<T>) -> (Vector3<T>, Vector3<T>) {
        let [j1, j2, ..] = self.joints;
        let t = j1.point + turn_back(&j1.axis, first, &(self.target_point - j1.point));
        let t = j2.point + turn_back(&j2.axis, second, &(t - j2.point));
        let axis = turn_back(
            &j2.axis,
            second,
            &turn_back(&j1.axis, first, &self.target_axis),
        );
        (t, axis)
    }

    /// The circle y(θ3) of t turned back by joint 3, and the θ3 part and
    /// the right-hand side of the two equations.
    fn reach(&self, t: &Vector3<T>) -> Reach<T> {
        let [_, _, j3, j4, ..] = self.joints;
        let two: T = constant(2.0);
        let (k3, q3, k4, q4) = (&j3.axis, &j3.point, &j4.axis, &j4.point);
        // y(θ3) = cy + cos θ3 ay + sin θ3 by (t turned back by θ3).
        let d = t - q3;
        let cy = q3 + k3 * k3.dot(&d);
        let ay = t - cy;
        let by = -k3.cross(&ay);
        let dy = cy - q4;
        let elbow_part = Matrix2::new(
            k4.dot(&ay),
            k4.dot(&by),
            two * dy.dot(&ay),
            two * dy.dot(&by),
        );
        let rhs = Vector2::new(
            k4.dot(&(self.circle[0] - cy)),
            self.wrist_reach - dy.norm_squared() - ay.norm_squared(),
        );
        Reach {
            circle: [dy, ay, by],
            elbow_part,
            rhs,
        }
    }

    /// The branch through (cos θ3, sin θ3) and (cos θ5, sin θ5): θ4 by
    /// subproblem 1 (x − q4 turned onto y − q4 about axis 4) and the
    /// residual.
    fn wrist_of(
        &self,
        reach: &Reach<T>,
        axis: &Vector3<T>,
        (u3, u5): (Turn<T>, Turn<T>),
        exact: bool,
    ) -> Wrist<T> {
        let [_, _, j3, j4, j5, j6] = self.joints;
        let k4 = &j4.axis;
        let [dy, ay, by] = reach.circle;
        let [cx, ax, bx] = self.circle;
        let y = dy + ay * u3.x + by * u3.y;
        let x = cx - j4.point + ax * u5.x + bx * u5.y;
        let (xp, yp) = (x - k4 * k4.dot(&x), y - k4 * k4.dot(&y));
        let u4 = Turn::new(xp.dot(&yp), k4.dot(&xp.cross(&yp)));
        let length = u4.norm();
        let scale = x.norm().max(y.norm());
        let exact4 = length > self.tolerances.singular * scale * scale
            && (xp.norm() - yp.norm()).abs() <= self.tolerances.reach * scale
            && k4.dot(&(x - y)).abs() <= self.tolerances.reach * scale;
        let u4 = if length > T::zero() {
            u4 / length
        } else {
            Turn::new(T::one(), T::zero())
        };
        let v = turn_back(
            &j5.axis,
            &u5,
            &turn_back(k4, &u4, &turn_back(&j3.axis, &u3, axis)),
        );
        Wrist {
            turns: [u3, u4, u5],
            residual: Vector2::new(self.across[0].dot(&v), self.across[1].dot(&v)),
            error: (v - j6.axis).norm(),
            exact: exact && exact4,
            gap: T::zero(),
        }
    }

    /// The branches at (t, axis) as grid samples ([`Self::wrists_at`]),
    /// and how many.
    fn samples_at(&self, t: &Vector3<T>, axis: &Vector3<T>) -> ([Sample<T>; 4], usize) {
        let (wrists, count) = self.wrists_at(t, axis);
        let mut samples = [Sample::blank(); 4];
        for (slot, wrist) in samples.iter_mut().zip(&wrists[..count]) {
            *slot = Sample::of(wrist);
        }
        (samples, count)
    }

    /// The branches with p's place t and R ω6 turned back by joints 1 and
    /// 2: the real ones, and where two are about to appear (the real part
    /// of a complex pair of the quartic's roots), one more, not exact, its
    /// error increased by how far it is from real.
    fn wrists_at(&self, t: &Vector3<T>, axis: &Vector3<T>) -> ([Wrist<T>; 4], usize) {
        let two: T = constant(2.0);
        let reach = self.reach(t);
        let (elbow_part, rhs) = (reach.elbow_part, reach.rhs);
        // wrist_part u5 = elbow_part u3 − rhs.
        let mut pairs = [(Turn::zeros(), Turn::zeros(), false, T::zero()); 4];
        let mut count = 0;
        match self.elbow {
            Elbow::Inverted { inverse, condition } => {
                // The better conditioned of the two parts inverted: the θ5
                // part (u5 affine in u3, a quartic in θ3) or, where the θ5
                // part is ill-conditioned (axes 4 and 5 near meeting or
                // parallel) and the θ3 part here is better, the θ3 part
                // (u3 affine in u5, a quartic in θ5).
                let reversed = if condition < constant(REVERSE_BELOW) {
                    let radius = reach.circle[1].norm_squared();
                    let spread = reach.circle[0].norm().max(radius.sqrt());
                    let here = elbow_part.determinant() / (radius * two * spread);
                    if here.abs() > condition {
                        elbow_part.try_inverse()
                    } else {
                        None
                    }
                } else {
                    None
                };
                // other = w u + w0 on the unit circle.
                let (w, w0) = match reversed {
                    Some(elbow_inverse) => (elbow_inverse * self.wrist_part, elbow_inverse * rhs),
                    None => (inverse * elbow_part, -(inverse * rhs)),
                };
                let s = w.transpose() * w;
                let wt0 = w.transpose() * w0;
                let half: T = constant(0.5);
                let (roots, found) = trig_roots([
                    w0.norm_squared() - T::one() + (s[(0, 0)] + s[(1, 1)]) * half,
                    two * wt0.x,
                    two * wt0.y,
                    (s[(0, 0)] - s[(1, 1)]) * half,
                    s[(0, 1)],
                ]);
                for &(u, real) in &roots[..found] {
                    let other = w * u + w0;
                    let length = other.norm();
                    let exact = real && (length - T::one()).abs() <= self.tolerances.singular;
                    let other = other / length;
                    let (u3, u5) = if reversed.is_some() {
                        (other, u)
                    } else {
                        (u, other)
                    };
                    // How far the two equations are from holding (scaled).
                    let gap = if real {
                        T::zero()
                    } else {
                        let e = elbow_part * u3 - self.wrist_part * u5 - rhs;
                        Vector2::new(e.x * self.lengths.x, e.y * self.lengths.y).norm()
                    };
                    pairs[count] = (u3, u5, exact, gap);
                    count += 1;
                }
            }
            Elbow::Singular { null, row } => {
                let (elbows, found, exact3) =
                    linear_roots(&(elbow_part.transpose() * null), null.dot(&rhs));
                for &u3 in &elbows[..found] {
                    let z = elbow_part * u3 - rhs;
                    let coefficients = self.wrist_part.row(row).transpose();
                    let (wrists, more, exact5) = linear_roots(&coefficients, z[row]);
                    for &u5 in &wrists[..more] {
                        pairs[count] = (u3, u5, exact3 && exact5, T::zero());
                        count += 1;
                    }
                }
            }
        }
        let mut wrists = [Wrist::blank(); 4];
        for (slot, &(u3, u5, exact, gap)) in wrists.iter_mut().zip(&pairs[..count]) {
            *slot = self.wrist_of(&reach, axis, (u3, u5), exact);
            slot.gap = gap;
        }
        (wrists, count)
    }

    /// The four equations at x = (θ1, θ2, θ3, θ5): the two of joints 3 and 5
    /// (scaled by the chain's size) and the residual; and the branch there.
    fn equations(&self, x: &Vector4<T>) -> (Vector4<T>, Wrist<T>) {
        let (t, axis) = self.turned_back(&cos_sin(x[0]), &cos_sin(x[1]));
        let reach = self.reach(&t);
        let (u3, u5) = (cos_sin(x[2]), cos_sin(x[3]));
        let e = reach.elbow_part * u3 - self.wrist_part * u5 - reach.rhs;
        let e = Vector2::new(e.x * self.lengths.x, e.y * self.lengths.y);
        let exact = e.norm() <= of_scalar(EQUATION_TOLERANCE, 1e-5);
        let wrist = self.wrist_of(&reach, &axis, (u3, u5), exact);
        (
            Vector4::new(e.x, e.y, wrist.residual.x, wrist.residual.y),
            wrist,
        )
    }

    /// The Jacobian of [`equations`](Self::equations) at x (by the chain
    /// rule: each joint's turn differentiated as ω × ·, θ4's angle between
    /// the projections as (ω4 × y⊥)·dy/|y⊥|² − (ω4 × x⊥)·dx/|x⊥|²).
    fn jacobian(&self, x: &Vector4<T>) -> Matrix4<T> {
        let [j1, j2, j3, j4, j5, _] = self.joints;
        let (u1, u2, u3, u5) = (cos_sin(x[0]), cos_sin(x[1]), cos_sin(x[2]), cos_sin(x[3]));
        let (k3, k4, k5) = (&j3.axis, &j4.axis, &j5.axis);
        let t1 = j1.point + turn_back(&j1.axis, &u1, &(self.target_point - j1.point));
        let a1 = turn_back(&j1.axis, &u1, &self.target_axis);
        let t = j2.point + turn_back(&j2.axis, &u2, &(t1 - j2.point));
        let a = turn_back(&j2.axis, &u2, &a1);
        let dt = [
            turn_back(&j2.axis, &u2, &(-j1.axis.cross(&(t1 - j1.point)))),
            -j2.axis.cross(&(t - j2.point)),
        ];
        let da = [
            turn_back(&j2.axis, &u2, &(-j1.axis.cross(&a1))),
            -j2.axis.cross(&a),
        ];
        let y = j3.point + turn_back(k3, &u3, &(t - j3.point));
        let [centre, ax, bx] = self.circle;
        let xa = centre + ax * u5.x + bx * u5.y;
        let (yr, xr) = (y - j4.point, xa - j4.point);
        let (xp, yp) = (xr - k4 * k4.dot(&xr), yr - k4 * k4.dot(&yr));
        let u4 = Turn::new(xp.dot(&yp), k4.dot(&xp.cross(&yp)));
        let length = u4.norm();
        let u4 = if length > T::zero() {
            u4 / length
        } else {
            Turn::new(T::one(), T::zero())
        };
        let gy = k4.cross(&yp) / yp.norm_squared();
        let gx = k4.cross(&xp) / xp.norm_squared();
        let w3 = turn_back(k3, &u3, &a);
        let w4 = turn_back(k4, &u4, &w3);
        let v = turn_back(k5, &u5, &w4);
        let dv4 = turn_back(k5, &u5, &(-k4.cross(&w4)));
        let two: T = constant(2.0);
        let column = |de: Vector2<T>, dv: Vector3<T>| {
            Vector4::new(
                de.x * self.lengths.x,
                de.y * self.lengths.y,
                self.across[0].dot(&dv),
                self.across[1].dot(&dv),
            )
        };
        let elbow = |dy: Vector3<T>, dv: Vector3<T>| {
            column(
                Vector2::new(k4.dot(&dy), two * yr.dot(&dy)),
                dv + dv4 * gy.dot(&dy),
            )
        };
        let back = |d: &Vector3<T>| turn_back(k5, &u5, &turn_back(k4, &u4, &turn_back(k3, &u3, d)));
        let dx = k5.cross(&(xa - centre));
        Matrix4::from_columns(&[
            elbow(turn_back(k3, &u3, &dt[0]), back(&da[0])),
            elbow(turn_back(k3, &u3, &dt[1]), back(&da[1])),
            elbow(
                -k3.cross(&(y - j3.point)),
                turn_back(k5, &u5, &turn_back(k4, &u4, &(-k3.cross(&w3)))),
            ),
            column(
                Vector2::new(-k4.dot(&dx), -two * xr.dot(&dx)),
                -k5.cross(&v) - dv4 * gx.dot(&dx),
            ),
        ])
    }

    /// Newton steps on the four equations from `start` (the Jacobian
    /// [`jacobian`](Self::jacobian), a halving line search), each equation
    /// multiplied by Π (1 + 1/|x − r|²) over the roots r of `deflated`
    /// (deflation: the roots found already repel); the root, its branch and
    /// the sign of the Jacobian's determinant there, or, when the steps come
    /// within [`KNOWN`] of a root of `known`, that root's index.
    fn newton(
        &self,
        start: &Vector4<T>,
        deflated: &[Vector4<T>],
        known: &[Vector4<T>],
    ) -> Result<(Vector4<T>, Wrist<T>, i8), usize> {
        let factor = |x: &Vector4<T>| {
            deflated.iter().fold(T::one(), |f, r| {
                let d = Vector4::from_fn(|i, _| wrap(x[i] - r[i])).norm_squared();
                f * (T::one() + T::one() / d.max(T::default_epsilon()))
            })
        };
        // The factor and its gradient over the factor: Σ −2δ / (d² (d² + 1)).
        let deflation = |x: &Vector4<T>| {
            let mut gradient = Vector4::zeros();
            let mut f = T::one();
            for r in deflated {
                let delta = Vector4::from_fn(|i, _| wrap(x[i] - r[i]));
                let d = delta.norm_squared().max(T::default_epsilon());
                f *= T::one() + T::one() / d;
                gradient -= delta * (constant::<T>(2.0) / (d * (d + T::one())));
            }
            (f, gradient)
        };
        let mut x = *start;
        let (mut e, mut wrist) = self.equations(&x);
        let mut merit = e * factor(&x);
        let mut sign = 0;
        let done: T = of_scalar(1e-15, 1e-7);
        let largest: T = constant(0.5);
        for iteration in 0..NEWTON_STEPS {
            if e.norm() <= done {
                break;
            }
            // Not converging: given up.
            if iteration >= SLOW_AFTER && e.norm() > constant(SLOW) {
                break;
            }
            let jacobian = {
                let (f, gradient) = deflation(&x);
                self.jacobian(&x) * f + e * gradient.transpose() * f
            };
            let lu = jacobian.lu();
            sign = if lu.determinant() > T::zero() { 1 } else { -1 };
            let Some(mut step) = lu.solve(&(-merit)) else {
                break;
            };
            let length = step.norm();
            if length.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
                break;
            }
            if length > largest {
                step *= largest / length;
            }
            let mut accepted = false;
            for _ in 0..8 {
                let next = x + step;
                let (next_e, next_wrist) = self.equations(&next);
                let next_merit = next_e * factor(&next);
                if next_merit.norm() < merit.norm() {
                    (x, e, wrist, merit) = (next, next_e, next_wrist, next_merit);
                    accepted = true;
                    break;
                }
                step *= constant::<T>(0.5);
            }
            if !accepted || step.norm() <= of_scalar(1e-15, 1e-7) {
                break;
            }
            let near = constant::<T>(KNOWN * KNOWN);
            if let Some(index) = known
                .iter()
                .position(|r| Vector4::from_fn(|i, _| wrap(x[i] - r[i])).norm_squared() <= near)
            {
                return Err(index);
            }
        }
        Ok((x, wrist, sign))
    }

    /// The six angles of a root: θ6 by subproblem 1 (a direction ⊥ ω6
    /// turned onto R5ᵀ ⋯ R1ᵀ R of it).
    fn complete(&self, x: &Vector4<T>, wrist: &Wrist<T>, rotation: &Matrix3<T>) -> ([T; 6], bool) {
        let [j1, j2, j3, j4, j5, j6] = self.joints;
        let [u3, u4, u5] = wrist.turns;
        let (u1, u2) = (cos_sin(x[0]), cos_sin(x[1]));
        let across = self.across[0];
        let mut w = rotation * across;
        for (joint, u) in [(j1, &u1), (j2, &u2), (j3, &u3), (j4, &u4), (j5, &u5)] {
            w = turn_back(&joint.axis, u, &w);
        }
        let u6 = Turn::new(across.dot(&w), j6.axis.dot(&across.cross(&w)));
        let exact6 = (u6.norm() - T::one()).abs() <= self.tolerances.reach;
        let exact =
            wrist.exact && exact6 && wrist.residual.norm() <= of_scalar(EQUATION_TOLERANCE, 1e-5);
        ([x[0], x[1], x[2], angle(&u4), x[3], angle(&u6)], exact)
    }
}

/// |det J| over the product of the lengths of J's columns (Hadamard's
/// ratio): in [0, 1], 1 for orthogonal columns, 0 for a singular J.
fn conditioning<T: Real>(jacobian: &Matrix4<T>) -> T {
    let lengths = jacobian
        .column_iter()
        .fold(T::one(), |product, column| product * column.norm());
    if lengths > T::zero() {
        jacobian.determinant().abs() / lengths
    } else {
        T::zero()
    }
}

/// A point on axis 6 off axis 5: the point of axis 6 nearest axis 5, moved
/// along axis 6 by `length` when axes 5 and 6 (nearly) meet.
fn point_on_axis_6<T: Real>(j5: &Joint<T>, j6: &Joint<T>, length: T) -> Vector3<T> {
    let (u, v, w) = (j6.axis, j5.axis, j6.point - j5.point);
    let c = u.dot(&v);
    let across = T::one() - c * c;
    let foot = if across > constant(1e-12) {
        j6.point + u * ((c * v.dot(&w) - u.dot(&w)) / across)
    } else {
        j6.point
    };
    let off = (foot - j5.point - v * v.dot(&(foot - j5.point))).norm();
    if off < length * constant(0.2) {
        foot + u * length
    } else {
        foot
    }
}

/// Two unit directions ⊥ the unit `axis`.
fn across<T: Real>(axis: &Vector3<T>) -> [Vector3<T>; 2] {
    let pick = if axis.x.abs() < constant(0.6) {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let a = (pick - axis * axis.dot(&pick)).normalize();
    [a, axis.cross(&a)]
}

/// The problem of one target, and g = g_d g0⁻¹.
fn problem<'a, T: Real>(
    joints: &'a [Joint<T>; 6],
    home_pose: &Se3<T>,
    target: &Se3<T>,
) -> (General<'a, T>, Se3<T>) {
    let [_, _, _, j4, j5, j6] = joints;
    let g = target.compose(&home_pose.inverse());
    // The chain's size: the spread of its joints' points.
    let size = joints
        .iter()
        .map(|j| (j.point - joints[0].point).norm())
        .fold(T::zero(), |a, b| a.max(b))
        .max(constant(1e-3));
    let p = point_on_axis_6(j5, j6, size * constant(0.5));
    let d = p - j5.point;
    let centre = j5.point + j5.axis * j5.axis.dot(&d);
    let a = p - centre;
    let b = j5.axis.cross(&a);
    let two: T = constant(2.0);
    let dx = centre - j4.point;
    let wrist_part = Matrix2::new(
        j4.axis.dot(&a),
        j4.axis.dot(&b),
        two * dx.dot(&a),
        two * dx.dot(&b),
    );
    // Scale-free: rows over their largest sizes, |a| and 2 |a| max(|dx|, |a|).
    let (r, reach) = (a.norm(), dx.norm().max(a.norm()));
    let normalised = wrist_part.determinant() / (r * r * two * reach);
    let elbow = if normalised.abs() > of_scalar(1e-9, 1e-5) {
        Elbow::Inverted {
            inverse: wrist_part.try_inverse().unwrap_or(Matrix2::zeros()),
            condition: normalised.abs(),
        }
    } else {
        let height = wrist_part.row(0).transpose();
        let distance = wrist_part.row(1).transpose() / (two * reach);
        let (row, dominant) = if height.norm() >= distance.norm() {
            (0, height)
        } else {
            (1, wrist_part.row(1).transpose())
        };
        let e = dominant.normalize();
        let rows = [height, wrist_part.row(1).transpose()];
        Elbow::Singular {
            null: Vector2::new(rows[1].dot(&e), -rows[0].dot(&e)),
            row,
        }
    };
    let general = General {
        joints,
        circle: [centre, a, b],
        wrist_part,
        wrist_reach: dx.norm_squared() + a.norm_squared(),
        elbow,
        lengths: Vector2::new(T::one() / size, T::one() / (size * size)),
        target_point: g.rotation * p + g.translation,
        target_axis: g.rotation * j6.axis,
        across: across(&j6.axis),
        tolerances: Tolerances::of_scalar(),
    };
    (general, g)
}

/// The roots (u, v) in the unit square (a margin of [`MARGIN`] around it) of
/// the bilinear interpolation of the corner values f00, f10, f01, f11 (two
/// at most).
fn bilinear_roots<T: Real>(
    f00: &Vector2<T>,
    f10: &Vector2<T>,
    f01: &Vector2<T>,
    f11: &Vector2<T>,
) -> ([(T, T); 2], usize) {
    let cross = |a: &Vector2<T>, b: &Vector2<T>| a.x * b.y - a.y * b.x;
    // f = a + b u + c v + d u v; (a + b u) + (c + d u) v = 0.
    let (a, b, c) = (*f00, f10 - f00, f01 - f00);
    let d = f11 - f10 - f01 + f00;
    let (qa, qb, qc) = (cross(&b, &d), cross(&a, &d) + cross(&b, &c), cross(&a, &c));
    let margin: T = constant(MARGIN);
    let (low, high) = (-margin, T::one() + margin);
    let mut us = [T::zero(); 2];
    let mut n = 0;
    let size = qb.abs().max(qa.abs()).max(qc.abs());
    if qa.abs() <= constant::<T>(1e-12) * size {
        if qb != T::zero() {
            us[0] = -qc / qb;
            n = 1;
        }
    } else {
        let discriminant = qb * qb - constant::<T>(4.0) * qa * qc;
        if discriminant >= T::zero() {
            let root = discriminant.sqrt();
            let big = if qb > T::zero() {
                -qb - root
            } else {
                -qb + root
            } / constant(2.0);
            us[0] = big / qa;
            us[1] = if big != T::zero() {
                qc / big
            } else {
                T::zero()
            };
            n = 2;
        }
    }
    let mut out = [(T::zero(), T::zero()); 2];
    let mut count = 0;
    for &u in &us[..n] {
        if !(u >= low && u <= high) {
            continue;
        }
        let w = c + d * u;
        let length = w.norm_squared();
        if length.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            continue;
        }
        let v = -(a + b * u).dot(&w) / length;
        if v >= low && v <= high {
            out[count] = (u, v);
            count += 1;
        }
    }
    (out, count)
}

/// Every solution of a 6-joint revolute chain by the 2D search over θ1 and
/// θ2 (the module docs), for the tool pose `target`. Exact solutions first;
/// up to 16.
///
/// # Example
///
/// ```
/// use screwgen::__private::general_search;
/// use screwgen::nalgebra::{Matrix3, Vector3};
/// use screwgen::{Chain, Joint, PoeChain, Se3};
///
/// // No two axes meet or are parallel.
/// let joints = [
///     Joint::revolute(Vector3::z(), Vector3::zeros()),
///     Joint::revolute(Vector3::new(0.0, 0.8, 0.6), Vector3::new(0.05, 0.0, 0.3)),
///     Joint::revolute(Vector3::new(0.6, 0.8, 0.0), Vector3::new(0.0, 0.1, 0.7)),
///     Joint::revolute(Vector3::new(0.0, 0.6, -0.8), Vector3::new(0.4, 0.0, 0.8)),
///     Joint::revolute(Vector3::new(0.8, 0.0, 0.6), Vector3::new(0.6, 0.1, 0.7)),
///     Joint::revolute(Vector3::new(0.0, 0.8, 0.6), Vector3::new(0.7, 0.0, 0.9)),
/// ];
/// let home = Se3::from_parts(Matrix3::identity(), Vector3::new(0.8, 0.1, 1.0));
/// let theta: [f64; 6] = [0.3, -0.5, 0.9, 1.2, -0.7, 0.4];
/// let target = PoeChain::new(joints, home).unwrap().forward_kinematics(&theta);
/// let solutions = general_search(&joints, &home, &target);
/// assert!(solutions.iter().any(|s| s.iter().zip(&theta).all(|(a, b)| (a - b).abs() < 1e-8)));
/// ```
pub fn general_search<T: Real>(
    joints: &[Joint<T>; 6],
    home_pose: &Se3<T>,
    target: &Se3<T>,
) -> IkSolutions<T, 6> {
    let revolute = core::array::from_fn(|i| !matches!(joints[i].kind, JointKind::Prismatic));
    let mut solutions = IkSolutions::empty(revolute);
    if !solvable(target, &None) {
        return solutions;
    }
    let (general, g) = problem(joints, home_pose, target);
    // The grid: each branch's (cos θ3, sin θ3, cos θ5, sin θ5) and error at each (θ1, θ2).
    let step: T = constant(core::f64::consts::TAU / GRID as f64);
    let at = |i: usize| -T::pi() + step * constant(i as f64);
    let turns: [Turn<T>; GRID] = core::array::from_fn(|i| cos_sin(at(i)));
    let mut cells = [[([Sample::blank(); 4], 0usize); GRID]; GRID];
    // |v − ω6| < √2: v · ω6 > 0 (the residual's other zero is v = −ω6).
    let hemisphere: T = constant(core::f64::consts::SQRT_2);
    let [j1, j2, ..] = joints;
    for (i, first) in turns.iter().enumerate() {
        let t1 = j1.point + turn_back(&j1.axis, first, &(general.target_point - j1.point));
        let axis1 = turn_back(&j1.axis, first, &general.target_axis);
        for (j, second) in turns.iter().enumerate() {
            let t = j2.point + turn_back(&j2.axis, second, &(t1 - j2.point));
            let axis = turn_back(&j2.axis, second, &axis1);
            cells[i][j] = general.samples_at(&t, &axis);
        }
    }
    let mut rough = IkSolutions::empty(revolute);
    // The exact roots found (a run that comes near one stops).
    let mut known = [Vector4::zeros(); MAX_SOLUTIONS];
    let mut known_count = 0;
    let mut run = |start: &Vector4<T>, deflations: usize| {
        let mut roots = [Vector4::zeros(); DEFLATIONS + 1];
        for k in 0..=deflations.min(DEFLATIONS) {
            let (x, wrist, sign) = match general.newton(start, &roots[..k], &known[..known_count]) {
                Ok(found) => found,
                Err(index) => {
                    roots[k] = known[index];
                    continue;
                }
            };
            roots[k] = x;
            let (angles, exact) = general.complete(&x, &wrist, &g.rotation);
            if exact && conditioning(&general.jacobian(&x)) < constant(ILL_CONDITIONED) {
                solutions.mark_near_singularity();
            }
            if exact && known_count < MAX_SOLUTIONS {
                known[known_count] = x;
                known_count += 1;
            }
            let branch = Branch {
                shoulder: 0,
                elbow: 0,
                wrist: sign,
            };
            // Least-squares ones aside: most are near an exact one.
            let set = if exact { &mut solutions } else { &mut rough };
            add_checked(set, joints, home_pose, target, (angles, exact, branch));
        }
    };
    let bisect_folds = matches!(general.elbow, Elbow::Inverted { condition, .. } if condition < constant(REVERSE_BELOW));
    let threshold: T = constant(0.75);
    let same: T = constant(0.25);
    let follow: T = constant(FOLLOW);
    let near_double: T = constant(NEAR_DOUBLE);
    for i in 0..GRID {
        for j in 0..GRID {
            let (samples, count) = &cells[i][j];
            for sample in &samples[..*count] {
                if sample.error > threshold {
                    continue;
                }
                // A minimum of its branch over the eight neighbours (the
                // branch there the nearest, if near); of equal ones, the
                // first in the scan.
                let here = i * GRID + j;
                let minimum = [GRID - 1, 0, 1].iter().all(|&di| {
                    [GRID - 1, 0, 1].iter().all(|&dj| {
                        let (ni, nj) = ((i + di) % GRID, (j + dj) % GRID);
                        if di == 0 && dj == 0 {
                            return true;
                        }
                        let (others, n) = &cells[ni][nj];
                        let Some(other) = others[..*n]
                            .iter()
                            .map(|o| (o.distance(sample), o.error))
                            .reduce(|a, b| if b.0 < a.0 { b } else { a })
                        else {
                            return true;
                        };
                        other.0 > same
                            || other.1 > sample.error
                            || (other.1 == sample.error && ni * GRID + nj > here)
                    })
                });
                // Where branches appear: a complex pair's real part next to
                // real branches.
                let fold = !bisect_folds
                    && sample.gap > T::zero()
                    && sample.error - sample.gap < threshold
                    && [(1, 0), (GRID - 1, 0), (0, 1), (0, GRID - 1)]
                        .iter()
                        .any(|&(di, dj)| {
                            let (others, n) = &cells[(i + di) % GRID][(j + dj) % GRID];
                            others[..*n]
                                .iter()
                                .any(|o| o.gap == T::zero() && o.distance(sample) <= follow)
                        });
                // Near a double root: another branch here is near.
                let double = samples[..*count]
                    .iter()
                    .any(|o| !core::ptr::eq(o, sample) && o.distance(sample) <= near_double);
                if minimum || fold || double {
                    let start =
                        Vector4::new(at(i), at(j), angle(&sample.elbow), angle(&sample.wrist));
                    run(&start, DEFLATIONS);
                }
                // The cell from (i, j) to (i + 1, j + 1): the branch at its
                // other corners (the nearest, if near), and the roots of the
                // residual interpolated bilinearly.
                // The nearest of a corner's branches to `near`, if near.
                let corner = |di: usize, dj: usize, near: &Sample<T>| {
                    let (others, n) = &cells[(i + di) % GRID][(j + dj) % GRID];
                    others[..*n]
                        .iter()
                        .copied()
                        .filter(|o| o.error < hemisphere)
                        .map(|o| (o.distance(near), o))
                        .reduce(|a, b| if b.0 < a.0 { b } else { a })
                        .filter(|o| o.0 <= follow)
                        .map(|o| o.1)
                };
                if sample.error >= hemisphere {
                    continue;
                }
                let (Some(s10), Some(s01)) = (corner(1, 0, sample), corner(0, 1, sample)) else {
                    continue;
                };
                // The far corner's nearest to the turns extrapolated.
                let predicted = Sample {
                    elbow: s10.elbow + s01.elbow - sample.elbow,
                    wrist: s10.wrist + s01.wrist - sample.wrist,
                    ..*sample
                };
                let Some(s11) = corner(1, 1, &predicted) else {
                    continue;
                };
                let (roots, found) = bilinear_roots(
                    &sample.residual,
                    &s10.residual,
                    &s01.residual,
                    &s11.residual,
                );
                for &(u, v) in &roots[..found] {
                    let mix = |f: &dyn Fn(&Sample<T>) -> Turn<T>| {
                        f(sample) * ((T::one() - u) * (T::one() - v))
                            + f(&s10) * (u * (T::one() - v))
                            + f(&s01) * ((T::one() - u) * v)
                            + f(&s11) * (u * v)
                    };
                    let start = Vector4::new(
                        at(i) + step * u,
                        at(j) + step * v,
                        angle(&mix(&|s| s.elbow)),
                        angle(&mix(&|s| s.wrist)),
                    );
                    run(&start, 0);
                }
            }
        }
    }
    // Folds: where the number of real branches changes along a grid edge,
    // a pair of branches merges; next to a fold they move fast, so a
    // solution there may have no start above. Where the θ5 part is
    // ill-conditioned (folds sharp), the edge is bisected towards the fold
    // and the merging pair (the nearest two) is a start.
    let real = |cell: &([Sample<T>; 4], usize)| {
        cell.0[..cell.1]
            .iter()
            .filter(|s| s.gap == T::zero())
            .count()
    };
    let lowest = |cell: &([Sample<T>; 4], usize)| {
        cell.0[..cell.1]
            .iter()
            .map(|s| s.error)
            .fold(constant::<T>(16.0), |a, b| a.min(b))
    };
    let half: T = constant(0.5);
    let (fold_error, fold_start): (T, T) = (constant(FOLD_ERROR), constant(FOLD_START));
    for i in 0..if bisect_folds { GRID } else { 0 } {
        for j in 0..GRID {
            for (di, dj) in [(1, 0), (0, 1)] {
                let (here, there) = (&cells[i][j], &cells[(i + di) % GRID][(j + dj) % GRID]);
                let (count_here, count_there) = (real(here), real(there));
                if count_here == count_there || lowest(here).min(lowest(there)) > fold_error {
                    continue;
                }
                let (di, dj): (T, T) = (constant(di as f64), constant(dj as f64));
                let along = |s: T| {
                    let (t, axis) = general.turned_back(
                        &cos_sin(at(i) + step * s * di),
                        &cos_sin(at(j) + step * s * dj),
                    );
                    general.samples_at(&t, &axis)
                };
                let few = count_here.min(count_there);
                // From the end with more real branches.
                let ((mut from, mut from_cell), (to, to_cell)) = if count_here > count_there {
                    ((T::zero(), *here), (T::one(), *there))
                } else {
                    ((T::one(), *there), (T::zero(), *here))
                };
                // Two folds on one edge at most (four branches to none).
                for _ in 0..2 {
                    let more = real(&from_cell);
                    if more <= few {
                        break;
                    }
                    let ((mut lo, mut lo_cell), (mut hi, mut hi_cell)) =
                        ((from, from_cell), (to, to_cell));
                    for _ in 0..FOLD_BISECTIONS {
                        let mid = (lo + hi) * half;
                        let cell = along(mid);
                        if real(&cell) == more {
                            (lo, lo_cell) = (mid, cell);
                        } else {
                            (hi, hi_cell) = (mid, cell);
                        }
                    }
                    let branches = &lo_cell.0[..lo_cell.1];
                    let mut pair = None;
                    let mut nearest: T = constant(16.0);
                    for (a, first) in branches.iter().enumerate() {
                        for second in &branches[a + 1..] {
                            let d = first.distance(second);
                            if first.gap == T::zero() && second.gap == T::zero() && d < nearest {
                                nearest = d;
                                pair = Some((first, second));
                            }
                        }
                    }
                    if let Some((a, b)) = pair.filter(|(a, b)| a.error.min(b.error) <= fold_start) {
                        let start = Vector4::new(
                            at(i) + step * lo * di,
                            at(j) + step * lo * dj,
                            angle(&(a.elbow + b.elbow)),
                            angle(&(a.wrist + b.wrist)),
                        );
                        run(&start, 0);
                    }
                    if real(&hi_cell) >= more {
                        break;
                    }
                    (from, from_cell) = (hi, hi_cell);
                }
            }
        }
    }
    // The least-squares ones no exact one is near (within 1e-4 in every
    // joint: the same solution, not polished).
    let apart: T = of_scalar(1e-4, 1e-2);
    for entry in rough.entries() {
        let near = solutions
            .iter()
            .any(|s| (0..6).all(|i| wrap(s[i] - entry.theta[i]).abs() <= apart));
        if !near {
            add_checked(
                &mut solutions,
                joints,
                home_pose,
                target,
                (entry.theta, false, entry.branch),
            );
        }
    }
    solutions
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::chain_trait::Chain;
    use crate::chain::serial::poe::PoeChain;
    use screwgen_testkit::{angle_difference, Rng};

    fn unit(rng: &mut Rng) -> Vector3<f64> {
        rng.direction().into()
    }

    /// A random arm: axes in random directions through points along a
    /// random walk (no two axes parallel or meeting).
    fn random_arm(rng: &mut Rng) -> ([Joint<f64>; 6], Se3<f64>) {
        let mut point = Vector3::zeros();
        let joints = core::array::from_fn(|_| {
            let joint = Joint::revolute(unit(rng), point);
            point += unit(rng) * rng.uniform(0.1, 0.4);
            joint
        });
        (joints, Se3::from_parts(Matrix3::identity(), point))
    }

    /// 5 random arms × 40 configurations: every exact solution reaches the
    /// target, and the source is among the solutions unless the chain is
    /// within [`SINGULAR`] of a singularity there (the limit the module
    /// docs state).
    #[test]
    fn random_arms_reach_their_targets() {
        let mut rng = Rng::new(2525);
        let (mut singular, mut total, mut exact) = (0, 0, 0);
        for _ in 0..5 {
            let (joints, home) = random_arm(&mut rng);
            let chain = PoeChain::new(joints, home).unwrap();
            for _ in 0..40 {
                let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.1, 3.1));
                let target = chain.forward_kinematics(&theta);
                let solutions = general_search(&joints, &home, &target);
                for entry in solutions.entries() {
                    if entry.exact {
                        exact += 1;
                        let reached = chain.forward_kinematics(&entry.theta);
                        let error = (reached.to_homogeneous() - target.to_homogeneous()).amax();
                        assert!(error < 1e-10, "{error:e}");
                    }
                }
                total += 1;
                let found = solutions
                    .iter()
                    .any(|s| (0..6).all(|i| angle_difference(s[i], theta[i]).abs() < 1e-7));
                if !found {
                    let sigma = chain.body_jacobian(&theta).singular_values().min();
                    assert!(sigma < SINGULAR, "{theta:?} missed, σ_min {sigma:e}");
                    singular += 1;
                }
            }
        }
        println!("random arms: {total} configurations, {exact} exact solutions, {singular} near-singular sources missed");
    }

    /// The bound on the least singular value of the body Jacobian below
    /// which a missed source counts as singular.
    const SINGULAR: f64 = 1e-3;
}

#[cfg(test)]
mod jacobian {
    use super::*;
    use screwgen_testkit::Rng;

    /// The analytic Jacobian of the four equations against central
    /// differences, on random arms and points.
    #[test]
    fn the_jacobian_matches_finite_differences() {
        let mut rng = Rng::new(77);
        for _ in 0..20 {
            let mut point = Vector3::zeros();
            let joints: [Joint<f64>; 6] = core::array::from_fn(|_| {
                let joint = Joint::revolute(rng.direction().into(), point);
                point += Vector3::from(rng.direction()) * rng.uniform(0.1, 0.4);
                joint
            });
            let home = Se3::from_parts(Matrix3::identity(), point);
            let target = Se3::from_parts(Matrix3::identity(), point * 0.7);
            let (general, _) = problem(&joints, &home, &target);
            let x: Vector4<f64> = Vector4::from_fn(|_, _| rng.uniform(-3.0, 3.0));
            let analytic = general.jacobian(&x);
            let h = 1e-6;
            for k in 0..4 {
                let (mut plus, mut minus) = (x, x);
                plus[k] += h;
                minus[k] -= h;
                let column = (general.equations(&plus).0 - general.equations(&minus).0) / (2.0 * h);
                let error = (column - analytic.column(k)).amax();
                assert!(
                    error < 1e-6 * (1.0 + column.amax()),
                    "column {k}: {error:e}"
                );
            }
        }
    }
}
