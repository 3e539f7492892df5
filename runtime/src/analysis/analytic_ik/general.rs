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
//! by Newton). Otherwise one combination of the two equations holds θ3
//! alone and the other θ5 (each a cos + b sin = c, two roots). θ4 then by
//! subproblem 1. What is left is the orientation: R5ᵀ R4ᵀ ⋯ R1ᵀ R ω6 must be
//! ω6 (R6 keeps ω6), two conditions; its components along two directions
//! ⊥ ω6 are the residual F(θ1, θ2) of each of the (up to four) branches.
//!
//! The search: |R5ᵀ ⋯ R1ᵀ R ω6 − ω6|, the least over the branches, sampled
//! on a [`GRID`] × [`GRID`] grid over the torus; from each sample no larger
//! than its eight neighbours, Newton steps on F (the Jacobian by forward
//! differences, a halving line search, the branch followed by its nearest
//! (cos θ3, sin θ3, cos θ5, sin θ5)); then θ6 by subproblem 1 and the pose
//! checked through the joints' exponentials. A solution is exact when
//! |F| ≤ [`ALIGNMENT_TOLERANCE`], the subproblems are exact and the pose
//! reached is the target within [`POSE_TOLERANCE`](super::search::POSE_TOLERANCE); a root whose pose
//! misses by more than
//! [`LEAST_SQUARES_REACH`](super::search::LEAST_SQUARES_REACH) is dropped. What it can
//! miss: two solutions whose (θ1, θ2) lie within about one grid cell
//! (2π / [`GRID`]) of each other, where the sampled least shows one
//! minimum for both, and solutions next to where a branch appears or
//! vanishes (a double root of the quartic: a singular configuration).

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

use crate::analysis::analytic_ik::kernels::{solvable, turn};
use crate::analysis::analytic_ik::search::{add_checked, of_scalar, ALIGNMENT_TOLERANCE};
use crate::analysis::analytic_ik::solutions::{Branch, IkSolutions};
use crate::analysis::analytic_ik::subproblems::Tolerances;
use crate::chain::joint::{Joint, JointKind};
use crate::geometry::se3::Se3;
use crate::scalar::real::{constant, Real};

/// Samples of each searched angle over a turn.
pub const GRID: usize = 32;

/// Newton steps from a grid minimum at most.
const NEWTON_STEPS: usize = 24;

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

/// The real roots of t⁴ + b t³ + c t² + d t + e (Ferrari), each polished by
/// Newton steps; roots of a quadratic factor whose discriminant is a hair
/// below zero are kept as its double root (a tangency).
fn quartic_roots<T: Real>(b: T, c: T, d: T, e: T) -> ([T; 4], usize) {
    let mut roots = [T::zero(); 4];
    let mut count = 0;
    let (two, four, eight): (T, T, T) = (constant(2.0), constant(4.0), constant(8.0));
    let shift = b / four;
    let b2 = b * b;
    let p = c - constant::<T>(0.375) * b2;
    let q = d - b * c / two + b2 * b / eight;
    let r = e - b * d / four + b2 * c / constant(16.0) - constant::<T>(3.0 / 256.0) * b2 * b2;
    let scale = T::one() + p.abs() + q.abs().sqrt() + r.abs().sqrt().sqrt();
    let slack: T = constant(1e-9);
    let push_quadratic = |bq: T, cq: T, roots: &mut [T; 4], count: &mut usize| {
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
            roots[*count] = big;
            roots[*count + 1] = if big != T::zero() {
                cq / big
            } else {
                T::zero()
            };
            *count += 2;
        } else if discriminant >= -slack * size {
            roots[*count] = -bq / two;
            *count += 1;
        }
    };
    let mut depressed = [T::zero(); 4];
    let mut found = 0;
    if q.abs() <= constant::<T>(1e-12) * scale * scale * scale {
        // Biquadratic: y² = z with z² + p z + r = 0.
        let mut z = [T::zero(); 4];
        let mut zc = 0;
        push_quadratic(p, r, &mut z, &mut zc);
        for &z in &z[..zc] {
            if z >= T::zero() {
                let y = z.sqrt();
                depressed[found] = y;
                depressed[found + 1] = -y;
                found += 2;
            } else if z >= -slack * scale * scale {
                depressed[found] = T::zero();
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
    for &y in &depressed[..found] {
        let mut t = y - shift;
        for _ in 0..3 {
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
        roots[count] = t;
        count += 1;
    }
    (roots, count)
}

/// The roots (cos θ, sin θ) of g(θ) = c0 + c1 cos θ + c2 sin θ + c3 cos 2θ +
/// c4 sin 2θ: a quartic in tan((θ − θ0)/2), θ0 + π a quarter turn where |g|
/// is largest (the quartic's leading coefficient), so no root sits at
/// infinity.
fn trig_roots<T: Real>(c: [T; 5]) -> ([Turn<T>; 4], usize) {
    let mut out = [Turn::zeros(); 4];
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
    for (slot, &t) in out.iter_mut().zip(&roots[..count]) {
        let t2 = t * t;
        let phi = Turn::new((one - t2) / (one + t2), two * t / (one + t2));
        *slot = Turn::new(
            base.x * phi.x - base.y * phi.y,
            base.y * phi.x + base.x * phi.y,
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
}

impl<T: Real> Wrist<T> {
    fn blank() -> Self {
        Self {
            turns: [Turn::zeros(); 3],
            residual: Vector2::zeros(),
            error: T::zero(),
            exact: false,
        }
    }

    /// How far apart two branches are (their turns of joints 3 and 5).
    fn distance(&self, other: &Self) -> T {
        (self.turns[0] - other.turns[0]).norm_squared()
            + (self.turns[2] - other.turns[2]).norm_squared()
    }
}

/// A branch at a grid point: (cos θ3, sin θ3), (cos θ5, sin θ5) and its error.
#[derive(Clone, Copy, Debug)]
struct Sample<T> {
    elbow: Turn<T>,
    wrist: Turn<T>,
    error: T,
}

impl<T: Real> Sample<T> {
    fn blank() -> Self {
        Self {
            elbow: Turn::zeros(),
            wrist: Turn::zeros(),
            error: T::zero(),
        }
    }

    fn of(wrist: &Wrist<T>) -> Self {
        Self {
            elbow: wrist.turns[0],
            wrist: wrist.turns[2],
            error: wrist.error,
        }
    }

    fn distance(&self, other: &Self) -> T {
        (self.elbow - other.elbow).norm_squared() + (self.wrist - other.wrist).norm_squared()
    }

    /// A branch to follow from: its turns of joints 3 and 5.
    fn wrist(&self) -> Wrist<T> {
        Wrist {
            turns: [self.elbow, Turn::zeros(), self.wrist],
            ..Wrist::blank()
        }
    }
}

/// How joints 3 to 5 are solved: the θ5 part of the two equations inverted,
/// or, when it is singular, the combination free of θ5 (`null`) and the
/// row that holds θ5 (`row`).
#[derive(Clone, Copy, Debug)]
enum Elbow<T> {
    Inverted(Matrix2<T>),
    Singular { null: Vector2<T>, row: usize },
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
    /// g p.
    target_point: Vector3<T>,
    /// R ω6.
    target_axis: Vector3<T>,
    /// Two unit directions ⊥ ω6.
    across: [Vector3<T>; 2],
    tolerances: Tolerances<T>,
}

impl<T: Real> General<'_, T> {
    /// The branches at the turns of joints 1 and 2.
    fn wrists(&self, first: &Turn<T>, second: &Turn<T>) -> ([Wrist<T>; 4], usize) {
        let [j1, j2, ..] = self.joints;
        let t = j1.point + turn_back(&j1.axis, first, &(self.target_point - j1.point));
        let t = j2.point + turn_back(&j2.axis, second, &(t - j2.point));
        let axis = turn_back(
            &j2.axis,
            second,
            &turn_back(&j1.axis, first, &self.target_axis),
        );
        self.wrists_at(&t, &axis)
    }

    /// The branches with p's place t and R ω6 turned back by joints 1 and 2.
    fn wrists_at(&self, t: &Vector3<T>, axis: &Vector3<T>) -> ([Wrist<T>; 4], usize) {
        let [_, _, j3, j4, j5, _] = self.joints;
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
        let [cx, ax, bx] = self.circle;
        let rhs = Vector2::new(
            k4.dot(&(cx - cy)),
            self.wrist_reach - dy.norm_squared() - ay.norm_squared(),
        );
        // wrist_part u5 = elbow_part u3 − rhs.
        let mut pairs = [(Turn::zeros(), Turn::zeros(), false); 4];
        let mut count = 0;
        match self.elbow {
            Elbow::Inverted(inverse) => {
                let w = inverse * elbow_part;
                let w0 = -(inverse * rhs);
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
                for &u3 in &roots[..found] {
                    let u5 = w * u3 + w0;
                    let length = u5.norm();
                    let exact = (length - T::one()).abs() <= self.tolerances.singular;
                    pairs[count] = (u3, u5 / length, exact);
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
                        pairs[count] = (u3, u5, exact3 && exact5);
                        count += 1;
                    }
                }
            }
        }
        let mut wrists = [Wrist::blank(); 4];
        for (slot, &(u3, u5, exact)) in wrists.iter_mut().zip(&pairs[..count]) {
            let (u3, u5) = self.polished(&elbow_part, &rhs, u3, u5);
            let y = cy + ay * u3.x + by * u3.y - q4;
            let x = cx + ax * u5.x + bx * u5.y - q4;
            // θ4 by subproblem 1: x − q4 turned onto y − q4 about axis 4.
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
                &turn_back(k4, &u4, &turn_back(k3, &u3, axis)),
            );
            *slot = Wrist {
                turns: [u3, u4, u5],
                residual: Vector2::new(self.across[0].dot(&v), self.across[1].dot(&v)),
                error: (v - self.joints[5].axis).norm(),
                exact: exact && exact4,
            };
        }
        (wrists, count)
    }

    /// (cos θ3, sin θ3) and (cos θ5, sin θ5) polished by Newton steps on the
    /// two equations themselves (the quartic's roots lose digits where the
    /// θ5 part is nearly singular).
    fn polished(
        &self,
        elbow_part: &Matrix2<T>,
        rhs: &Vector2<T>,
        mut u3: Turn<T>,
        mut u5: Turn<T>,
    ) -> (Turn<T>, Turn<T>) {
        let half: T = constant(0.5);
        let small = |u: &Turn<T>, delta: T| {
            let (c, s) = (T::one() - delta * delta * half, delta);
            let turned = Turn::new(u.x * c - u.y * s, u.y * c + u.x * s);
            turned / turned.norm()
        };
        for _ in 0..2 {
            let error = elbow_part * u3 - self.wrist_part * u5 - rhs;
            let jacobian = Matrix2::from_columns(&[
                elbow_part * Turn::new(-u3.y, u3.x),
                -(self.wrist_part * Turn::new(-u5.y, u5.x)),
            ]);
            let Some(inverse) = jacobian.try_inverse() else {
                break;
            };
            let step = -(inverse * error);
            let limit: T = constant(0.1);
            if step.norm() > limit {
                break;
            }
            u3 = small(&u3, step.x);
            u5 = small(&u5, step.y);
        }
        (u3, u5)
    }

    /// The branch at (θ1, θ2) nearest `near`.
    fn follow(&self, theta: &Vector2<T>, near: &Wrist<T>) -> Option<Wrist<T>> {
        let (wrists, count) = self.wrists(&cos_sin(theta.x), &cos_sin(theta.y));
        wrists[..count].iter().copied().reduce(|a, b| {
            if b.distance(near) < a.distance(near) {
                b
            } else {
                a
            }
        })
    }

    /// Newton steps on the residual from a grid minimum; the root, its
    /// branch and the sign of the Jacobian's determinant there.
    fn newton(&self, mut theta: Vector2<T>, near: &Wrist<T>) -> Option<(Vector2<T>, Wrist<T>, i8)> {
        let mut wrist = self.follow(&theta, near)?;
        let h: T = of_scalar(1e-7, 1e-3);
        let mut sign = 0;
        let done: T = of_scalar(1e-15, 1e-7);
        let largest: T = constant(0.5);
        for _ in 0..NEWTON_STEPS {
            if wrist.residual.norm() <= done {
                break;
            }
            let (Some(dx), Some(dy)) = (
                self.follow(&(theta + Vector2::new(h, T::zero())), &wrist),
                self.follow(&(theta + Vector2::new(T::zero(), h)), &wrist),
            ) else {
                break;
            };
            let jacobian = Matrix2::from_columns(&[
                (dx.residual - wrist.residual) / h,
                (dy.residual - wrist.residual) / h,
            ]);
            let determinant = jacobian.determinant();
            sign = if determinant > T::zero() { 1 } else { -1 };
            let Some(inverse) = jacobian.try_inverse() else {
                break;
            };
            let mut step = -(inverse * wrist.residual);
            let length = step.norm();
            if length > largest {
                step *= largest / length;
            }
            let mut accepted = false;
            for _ in 0..6 {
                if let Some(next) = self.follow(&(theta + step), &wrist) {
                    if next.residual.norm() < wrist.residual.norm() {
                        theta += step;
                        wrist = next;
                        accepted = true;
                        break;
                    }
                }
                step *= constant::<T>(0.5);
            }
            if !accepted || step.norm() <= of_scalar(1e-15, 1e-7) {
                break;
            }
        }
        Some((theta, wrist, sign))
    }

    /// The six angles of a root: θ6 by subproblem 1 (a direction ⊥ ω6
    /// turned onto R5ᵀ ⋯ R1ᵀ R of it).
    fn complete(
        &self,
        theta: &Vector2<T>,
        wrist: &Wrist<T>,
        rotation: &Matrix3<T>,
    ) -> ([T; 6], bool) {
        let [j1, j2, j3, j4, j5, j6] = self.joints;
        let [u3, u4, u5] = wrist.turns;
        let (u1, u2) = (cos_sin(theta.x), cos_sin(theta.y));
        let across = self.across[0];
        let mut w = rotation * across;
        for (joint, u) in [(j1, &u1), (j2, &u2), (j3, &u3), (j4, &u4), (j5, &u5)] {
            w = turn_back(&joint.axis, u, &w);
        }
        let u6 = Turn::new(across.dot(&w), j6.axis.dot(&across.cross(&w)));
        let exact6 = (u6.norm() - T::one()).abs() <= self.tolerances.reach;
        let exact =
            wrist.exact && exact6 && wrist.residual.norm() <= of_scalar(ALIGNMENT_TOLERANCE, 1e-5);
        (
            [
                theta.x,
                theta.y,
                angle(&u3),
                angle(&u4),
                angle(&u5),
                angle(&u6),
            ],
            exact,
        )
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
        Elbow::Inverted(wrist_part.try_inverse().unwrap_or(Matrix2::zeros()))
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
        target_point: g.rotation * p + g.translation,
        target_axis: g.rotation * j6.axis,
        across: across(&j6.axis),
        tolerances: Tolerances::of_scalar(),
    };
    (general, g)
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
    let [j1, j2, ..] = joints;
    for (i, first) in turns.iter().enumerate() {
        let t1 = j1.point + turn_back(&j1.axis, first, &(general.target_point - j1.point));
        let axis1 = turn_back(&j1.axis, first, &general.target_axis);
        for (j, second) in turns.iter().enumerate() {
            let t = j2.point + turn_back(&j2.axis, second, &(t1 - j2.point));
            let axis = turn_back(&j2.axis, second, &axis1);
            let (wrists, count) = general.wrists_at(&t, &axis);
            let cell = &mut cells[i][j];
            for (slot, wrist) in cell.0.iter_mut().zip(&wrists[..count]) {
                *slot = Sample::of(wrist);
            }
            cell.1 = count;
        }
    }
    let threshold: T = constant(0.75);
    let same: T = constant(0.25);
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
                if !minimum {
                    continue;
                }
                let start = Vector2::new(at(i), at(j));
                let Some((theta, wrist, sign)) = general.newton(start, &sample.wrist()) else {
                    continue;
                };
                let (angles, exact) = general.complete(&theta, &wrist, &g.rotation);
                let branch = Branch {
                    shoulder: 0,
                    elbow: 0,
                    wrist: sign,
                };
                add_checked(
                    &mut solutions,
                    joints,
                    home_pose,
                    target,
                    (angles, exact, branch),
                );
            }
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

    #[test]
    fn random_arms_reach_their_targets() {
        let mut rng = Rng::new(2525);
        let (mut missed, mut total, mut exact) = (0, 0, 0);
        for _ in 0..5 {
            let (joints, home) = random_arm(&mut rng);
            let chain = PoeChain::new(joints, home).unwrap();
            for _ in 0..10 {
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
                    missed += 1;
                }
            }
        }
        println!("random arms: {missed} of {total} sources missed, {exact} exact solutions");
        assert!(missed * 10 <= total, "{missed} of {total}");
    }
}
