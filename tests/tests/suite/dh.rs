//! Denavit–Hartenberg forward kinematics (standard and modified), written
//! from the definitions and independent of screwgen's own math, and the
//! published DH tables of the catalog's real arms: the oracles of
//! `catalog_dh` and `jacobians`. (The seeded generator, the asserts and the
//! se(3) oracles are the workspace's test kit, `screwgen_testkit`.)

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Matrix3, Matrix4, Vector3};
use screwgen_testkit::se3::{homogeneous, rot_x, rot_z};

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
