//! Test oracles shared by the integration tests, written from the
//! definitions and independent of screwgen's own math: Denavit–Hartenberg
//! forward kinematics (standard and modified), the se(3) hat and vee maps,
//! the adjoint, the published DH tables of the catalog's real arms, and a
//! seeded random number generator.
//!
//! Every test binary uses a different subset of this module.
#![allow(dead_code)]

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Matrix3, Matrix4, Matrix6, SMatrix, Vector3, Vector6};

mod rng;

#[allow(unused_imports)] // not every test binary draws numbers
pub use rng::Rng;

// ---------------------------------------------------------------------------
// Comparisons

/// Largest absolute entry of `a - b`.
pub fn max_abs_diff<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
) -> f64 {
    (a - b).amax()
}

#[track_caller]
pub fn assert_close<const R: usize, const C: usize>(
    actual: &SMatrix<f64, R, C>,
    expected: &SMatrix<f64, R, C>,
    tolerance: f64,
    what: &str,
) {
    let error = max_abs_diff(actual, expected);
    assert!(
        error <= tolerance,
        "{what}: max |difference| {error:e} > {tolerance:e}\nactual: {actual}\nexpected: {expected}"
    );
}

// ---------------------------------------------------------------------------
// Rigid-body helpers, from the definitions

/// The skew-symmetric matrix w^ with w^ x = w × x.
pub fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// The 4 x 4 matrix of the twist [v; ω]: [[ω^, v], [0, 0]].
pub fn hat(twist: &Vector6<f64>) -> Matrix4<f64> {
    let v = Vector3::new(twist[0], twist[1], twist[2]);
    let w = Vector3::new(twist[3], twist[4], twist[5]);
    let mut m = Matrix4::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&skew(&w));
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&v);
    m
}

/// The inverse of `hat` on the se(3) part of a 4 x 4 matrix: [v; ω] with
/// v the top-right column and ω = (m32, m13, m21). The skew part is
/// symmetrized first, so a finite-difference estimate is read fairly.
pub fn vee(m: &Matrix4<f64>) -> Vector6<f64> {
    Vector6::new(
        m[(0, 3)],
        m[(1, 3)],
        m[(2, 3)],
        0.5 * (m[(2, 1)] - m[(1, 2)]),
        0.5 * (m[(0, 2)] - m[(2, 0)]),
        0.5 * (m[(1, 0)] - m[(0, 1)]),
    )
}

pub fn rotation_of(g: &Matrix4<f64>) -> Matrix3<f64> {
    g.fixed_view::<3, 3>(0, 0).into_owned()
}

pub fn translation_of(g: &Matrix4<f64>) -> Vector3<f64> {
    g.fixed_view::<3, 1>(0, 3).into_owned()
}

pub fn homogeneous(rotation: &Matrix3<f64>, translation: &Vector3<f64>) -> Matrix4<f64> {
    let mut g = Matrix4::identity();
    g.fixed_view_mut::<3, 3>(0, 0).copy_from(rotation);
    g.fixed_view_mut::<3, 1>(0, 3).copy_from(translation);
    g
}

/// g^{-1} = [[R^T, -R^T p], [0, 1]] for a rigid motion g = [[R, p], [0, 1]].
pub fn rigid_inverse(g: &Matrix4<f64>) -> Matrix4<f64> {
    let rt = rotation_of(g).transpose();
    homogeneous(&rt, &(-(rt * translation_of(g))))
}

/// Ad_g = [[R, p^ R], [0, R]] for twists ordered [v; ω].
pub fn adjoint(g: &Matrix4<f64>) -> Matrix6<f64> {
    let r = rotation_of(g);
    let p = translation_of(g);
    let mut ad = Matrix6::zeros();
    ad.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    ad.fixed_view_mut::<3, 3>(0, 3).copy_from(&(skew(&p) * r));
    ad.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    ad
}

pub fn rot_x(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

pub fn rot_y(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

pub fn rot_z(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

// ---------------------------------------------------------------------------
// Denavit–Hartenberg forward kinematics

fn rot_x4(angle: f64) -> Matrix4<f64> {
    homogeneous(&rot_x(angle), &Vector3::zeros())
}

fn rot_z4(angle: f64) -> Matrix4<f64> {
    homogeneous(&rot_z(angle), &Vector3::zeros())
}

fn trans_x4(distance: f64) -> Matrix4<f64> {
    homogeneous(&Matrix3::identity(), &Vector3::new(distance, 0.0, 0.0))
}

fn trans_z4(distance: f64) -> Matrix4<f64> {
    homogeneous(&Matrix3::identity(), &Vector3::new(0.0, 0.0, distance))
}

/// Standard (distal) DH link transform T_{i-1,i} = Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α).
pub fn dh_standard(a: f64, alpha: f64, d: f64, theta: f64) -> Matrix4<f64> {
    rot_z4(theta) * trans_z4(d) * trans_x4(a) * rot_x4(alpha)
}

/// Modified (proximal, Craig) DH link transform
/// T_{i-1,i} = Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i).
pub fn dh_modified(a: f64, alpha: f64, d: f64, theta: f64) -> Matrix4<f64> {
    rot_x4(alpha) * trans_x4(a) * rot_z4(theta) * trans_z4(d)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Standard (distal) DH.
    Standard,
    /// Modified (proximal) DH, Craig's convention.
    Modified,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// The joint variable adds to θ.
    Revolute,
    /// The joint variable adds to d.
    Prismatic,
}

/// One row of a DH table, as printed (for the modified convention `a` and
/// `alpha` are a_{i-1} and α_{i-1}), with the joint's range.
#[derive(Clone, Copy, Debug)]
pub struct DhRow {
    pub kind: JointKind,
    pub a: f64,
    pub alpha: f64,
    pub d: f64,
    pub theta: f64,
    pub lower: f64,
    pub upper: f64,
}

pub const fn revolute(a: f64, alpha: f64, d: f64, lower: f64, upper: f64) -> DhRow {
    DhRow {
        kind: JointKind::Revolute,
        a,
        alpha,
        d,
        theta: 0.0,
        lower,
        upper,
    }
}

pub const fn prismatic(a: f64, alpha: f64, theta: f64, lower: f64, upper: f64) -> DhRow {
    DhRow {
        kind: JointKind::Prismatic,
        a,
        alpha,
        d: 0.0,
        theta,
        lower,
        upper,
    }
}

/// A published DH table: the joint rows and an optional fixed last row
/// (the flange), all in one convention.
pub struct DhTable<const N: usize> {
    pub convention: Convention,
    pub rows: [DhRow; N],
    /// (a, α, d, θ) of a fixed flange row after the joints.
    pub flange: Option<(f64, f64, f64, f64)>,
}

impl<const N: usize> DhTable<N> {
    fn link(&self, a: f64, alpha: f64, d: f64, theta: f64) -> Matrix4<f64> {
        match self.convention {
            Convention::Standard => dh_standard(a, alpha, d, theta),
            Convention::Modified => dh_modified(a, alpha, d, theta),
        }
    }

    /// T_0n(q) (times the flange row, if any) as a plain product of link transforms.
    pub fn forward_kinematics(&self, q: &[f64; N]) -> Matrix4<f64> {
        let mut t = Matrix4::identity();
        for (row, &value) in self.rows.iter().zip(q) {
            let (d, theta) = match row.kind {
                JointKind::Revolute => (row.d, row.theta + value),
                JointKind::Prismatic => (row.d + value, row.theta),
            };
            t *= self.link(row.a, row.alpha, d, theta);
        }
        if let Some((a, alpha, d, theta)) = self.flange {
            t *= self.link(a, alpha, d, theta);
        }
        t
    }

    pub fn ranges(&self) -> [(f64, f64); N] {
        self.rows.map(|row| (row.lower, row.upper))
    }
}

fn degrees(value: f64) -> f64 {
    value * PI / 180.0
}

const TWO_PI: f64 = 2.0 * PI;

/// Universal Robots, "DH Parameters for calculations of kinematics and
/// dynamics", UR5 (CB3); all joints ±360° (UR5 technical specifications).
pub fn ur5_table() -> DhTable<6> {
    DhTable {
        convention: Convention::Standard,
        rows: [
            revolute(0.0, FRAC_PI_2, 0.089159, -TWO_PI, TWO_PI),
            revolute(-0.425, 0.0, 0.0, -TWO_PI, TWO_PI),
            revolute(-0.39225, 0.0, 0.0, -TWO_PI, TWO_PI),
            revolute(0.0, FRAC_PI_2, 0.10915, -TWO_PI, TWO_PI),
            revolute(0.0, -FRAC_PI_2, 0.09465, -TWO_PI, TWO_PI),
            revolute(0.0, 0.0, 0.0823, -TWO_PI, TWO_PI),
        ],
        flange: None,
    }
}

/// Universal Robots, "DH Parameters for calculations of kinematics and
/// dynamics", UR10 (CB3); all joints ±360° (UR10 technical specifications).
pub fn ur10_table() -> DhTable<6> {
    DhTable {
        convention: Convention::Standard,
        rows: [
            revolute(0.0, FRAC_PI_2, 0.1273, -TWO_PI, TWO_PI),
            revolute(-0.612, 0.0, 0.0, -TWO_PI, TWO_PI),
            revolute(-0.5723, 0.0, 0.0, -TWO_PI, TWO_PI),
            revolute(0.0, FRAC_PI_2, 0.163941, -TWO_PI, TWO_PI),
            revolute(0.0, -FRAC_PI_2, 0.1157, -TWO_PI, TWO_PI),
            revolute(0.0, 0.0, 0.0922, -TWO_PI, TWO_PI),
        ],
        flange: None,
    }
}

/// Franka Emika FCI documentation, "Denavit–Hartenberg parameters" (modified
/// DH, Craig) with the flange row, and the q_min / q_max joint limits.
pub fn panda_table() -> DhTable<7> {
    DhTable {
        convention: Convention::Modified,
        rows: [
            revolute(0.0, 0.0, 0.333, -2.8973, 2.8973),
            revolute(0.0, -FRAC_PI_2, 0.0, -1.7628, 1.7628),
            revolute(0.0, FRAC_PI_2, 0.316, -2.8973, 2.8973),
            revolute(0.0825, FRAC_PI_2, 0.0, -3.0718, -0.0698),
            revolute(-0.0825, -FRAC_PI_2, 0.384, -2.8973, 2.8973),
            revolute(0.0, FRAC_PI_2, 0.0, -0.0175, 3.7525),
            revolute(0.088, FRAC_PI_2, 0.0, -2.8973, 2.8973),
        ],
        flange: Some((0.0, 0.0, 0.107, 0.0)),
    }
}

/// KUKA LBR iiwa 14 R820 specification: link lengths 360, 420, 400 mm and
/// 126 mm to the flange, as a standard-DH table; axis ranges ±170°, ±120°,
/// ±170°, ±120°, ±170°, ±120°, ±175°.
pub fn iiwa14_table() -> DhTable<7> {
    let (a, b, c) = (degrees(170.0), degrees(120.0), degrees(175.0));
    DhTable {
        convention: Convention::Standard,
        rows: [
            revolute(0.0, -FRAC_PI_2, 0.36, -a, a),
            revolute(0.0, FRAC_PI_2, 0.0, -b, b),
            revolute(0.0, FRAC_PI_2, 0.42, -a, a),
            revolute(0.0, -FRAC_PI_2, 0.0, -b, b),
            revolute(0.0, -FRAC_PI_2, 0.4, -a, a),
            revolute(0.0, FRAC_PI_2, 0.0, -b, b),
            revolute(0.0, 0.0, 0.126, -c, c),
        ],
        flange: None,
    }
}

/// Omron/Adept Cobra s600: links 325 and 275 mm, quill stroke 210 mm, J1
/// ±105°, J2 ±150°, J4 ±360°; flange height 0.387 m at the top of the stroke
/// (Corke's standard-DH model).
pub fn cobra_s600_table() -> DhTable<4> {
    let (j1, j2) = (degrees(105.0), degrees(150.0));
    DhTable {
        convention: Convention::Standard,
        rows: [
            revolute(0.325, 0.0, 0.387, -j1, j1),
            revolute(0.275, PI, 0.0, -j2, j2),
            prismatic(0.0, 0.0, 0.0, 0.0, 0.21),
            revolute(0.0, 0.0, 0.0, -TWO_PI, TWO_PI),
        ],
        flange: None,
    }
}
