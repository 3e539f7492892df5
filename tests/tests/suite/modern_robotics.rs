//! The Modern Robotics library's published examples (Lynch and Park,
//! <https://github.com/NxRLab/ModernRobotics>, `packages/Python/modern_robotics/core.py`,
//! docstrings of `FKinBody`, `FKinSpace`, `JacobianBody`, `JacobianSpace`).
//!
//! Modern Robotics writes a screw axis S = (ω, v) (angular part first); we
//! write ξ = [v; ω]. Each screw is converted to our syntax by hand: the pitch
//! h = ω·v, a point q ⊥ ω on the axis from v - hω = -ω × q, a prismatic joint
//! when ω = 0. The published matrices are compared row-swapped to the
//! published digits.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Matrix4, SMatrix, Vector3};
use screwgen::{Chain, Kinematics};
use screwgen_testkit::assert_close;

/// Published values carry eight decimals.
const PUBLISHED: f64 = 1e-8;

/// The chain of the `FKinSpace` / `FKinBody` examples.
///
/// Slist (ω; v) = (0,0,1; 4,0,0), (0,0,0; 0,1,0), (0,0,-1; -6,0,-0.1):
/// - S1: h = 0, -ω × q = (4, 0, 0) gives q = (0, 4, 0);
/// - S2: ω = 0, prismatic along v = (0, 1, 0);
/// - S3: h = ω·v = 0.1, v - hω = (-6, 0, 0) = -ω × q gives q = (0, 6, 0).
///
/// M = [[-1, 0, 0, 0], [0, 1, 0, 6], [0, 0, -1, 2], [0, 0, 0, 1]].
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 4, 0]),
    prismatic(v = [0, 1, 0]),
    helical(omega = [0, 0, -1], q = [0, 6, 0], pitch = 0.1),
    g0(rotation = [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], translation = [0, 6, 2]),
)]
struct FkinExample;

/// The chain of the `JacobianSpace` / `JacobianBody` examples, four helical
/// joints. The examples list the same numbers as space screws (Slist) and as
/// body screws (Blist); with g0 = I the two agree, so one chain serves both.
///
/// Slist (ω; v) = (0,0,1; 0,0.2,0.2), (1,0,0; 2,0,3), (0,1,0; 0,2,1), (1,0,0; 0.2,0.3,0.4):
/// - S1: h = 0.2, v - hω = (0, 0.2, 0), q = (-0.2, 0, 0);
/// - S2: h = 2, v - hω = (0, 0, 3), q = (0, -3, 0);
/// - S3: h = 2, v - hω = (0, 0, 1), q = (1, 0, 0);
/// - S4: h = 0.2, v - hω = (0, 0.3, 0.4), q = (0, -0.4, 0.3).
#[derive(Kinematics)]
#[chain(
    helical(omega = [0, 0, 1], q = [-0.2, 0, 0], pitch = 0.2),
    helical(omega = [1, 0, 0], q = [0, -3, 0], pitch = 2),
    helical(omega = [0, 1, 0], q = [1, 0, 0], pitch = 2),
    helical(omega = [1, 0, 0], q = [0, -0.4, 0.3], pitch = 0.2),
    g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0, 0, 0]),
)]
struct JacobianExample;

/// A Modern Robotics 6 x N matrix (rows ω then v) in our row order (v then ω).
fn from_modern_robotics<const N: usize>(rows: [[f64; N]; 6]) -> SMatrix<f64, 6, N> {
    let mut m = SMatrix::<f64, 6, N>::zeros();
    for (i, row) in rows.iter().enumerate() {
        let ours = (i + 3) % 6;
        for (j, &value) in row.iter().enumerate() {
            m[(ours, j)] = value;
        }
    }
    m
}

/// Modern Robotics' screw lists, one screw (ω; v) per entry, as the columns
/// of a 6 x N matrix in our order.
fn screw_list<const N: usize>(screws: [[f64; 6]; N]) -> SMatrix<f64, 6, N> {
    let mut m = SMatrix::<f64, 6, N>::zeros();
    for (j, s) in screws.iter().enumerate() {
        for (i, &value) in s.iter().enumerate() {
            m[((i + 3) % 6, j)] = value;
        }
    }
    m
}

#[test]
fn fkin_space_and_fkin_body_example() {
    // Both docstrings: thetalist = [π/2, 3, π] gives
    // T = [[0, 1, 0, -5], [1, 0, 0, 4], [0, 0, -1, 1.68584073], [0, 0, 0, 1]].
    #[rustfmt::skip]
    let expected = Matrix4::new(
        0.0, 1.0, 0.0, -5.0,
        1.0, 0.0, 0.0, 4.0,
        0.0, 0.0, -1.0, 1.68584073,
        0.0, 0.0, 0.0, 1.0,
    );
    let pose = FkinExample.forward_kinematics(&[PI / 2.0, 3.0, PI]);
    assert_close(
        &pose.to_homogeneous(),
        &expected,
        PUBLISHED,
        "FKinSpace/FKinBody T",
    );
}

#[test]
fn fkin_example_screw_lists_at_home() {
    // At θ = 0, J^s is Slist and J^b is Blist: both published lists, not
    // only the one the chain was written from.
    let slist = screw_list([
        [0.0, 0.0, 1.0, 4.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, -1.0, -6.0, 0.0, -0.1],
    ]);
    let blist = screw_list([
        [0.0, 0.0, -1.0, 2.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.1],
    ]);
    let home = [0.0; 3];
    assert_close(&FkinExample.spatial_jacobian(&home), &slist, 1e-15, "Slist");
    assert_close(&FkinExample.body_jacobian(&home), &blist, 1e-15, "Blist");
    let m = FkinExample.forward_kinematics(&home);
    assert_close(
        &m.rotation,
        &Matrix3::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0),
        1e-15,
        "M rotation",
    );
    assert_close(
        &m.translation,
        &Vector3::new(0.0, 6.0, 2.0),
        1e-15,
        "M translation",
    );
}

const JACOBIAN_THETA: [f64; 4] = [0.2, 1.1, 0.1, 1.2];

#[test]
fn jacobian_space_example() {
    let expected = from_modern_robotics([
        [0.0, 0.98006658, -0.09011564, 0.95749426],
        [0.0, 0.19866933, 0.4445544, 0.28487557],
        [1.0, 0.0, 0.89120736, -0.04528405],
        [0.0, 1.95218638, -2.21635216, -0.51161537],
        [0.2, 0.43654132, -2.43712573, 2.77535713],
        [0.2, 2.96026613, 3.23573065, 2.22512443],
    ]);
    let js = JacobianExample.spatial_jacobian(&JACOBIAN_THETA);
    assert_close(&js, &expected, PUBLISHED, "JacobianSpace");
}

#[test]
fn jacobian_body_example() {
    let expected = from_modern_robotics([
        [-0.04528405, 0.99500417, 0.0, 1.0],
        [0.74359313, 0.09304865, 0.36235775, 0.0],
        [-0.66709716, 0.03617541, -0.93203909, 0.0],
        [2.32586047, 1.66809, 0.56410831, 0.2],
        [-1.44321167, 2.94561275, 1.43306521, 0.3],
        [-2.06639565, 1.82881722, -1.58868628, 0.4],
    ]);
    let jb = JacobianExample.body_jacobian(&JACOBIAN_THETA);
    assert_close(&jb, &expected, PUBLISHED, "JacobianBody");
}

#[test]
fn jacobian_example_screw_list_at_home() {
    let list = screw_list([
        [0.0, 0.0, 1.0, 0.0, 0.2, 0.2],
        [1.0, 0.0, 0.0, 2.0, 0.0, 3.0],
        [0.0, 1.0, 0.0, 0.0, 2.0, 1.0],
        [1.0, 0.0, 0.0, 0.2, 0.3, 0.4],
    ]);
    let home = [0.0; 4];
    assert_close(
        &JacobianExample.spatial_jacobian(&home),
        &list,
        1e-15,
        "Slist",
    );
    assert_close(&JacobianExample.body_jacobian(&home), &list, 1e-15, "Blist");
}
