#![deny(warnings)]
use screwgen::{Chain, Kinematics};

/// The planar RR example: a two-link arm in the plane.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 0, 1], q = [l1, 0, 0]),
    g0(translation = [l1 + l2, 0, 0]),
)]
pub struct PlanarRR {
    pub l1: f64,
    pub l2: f64,
}

#[test]
fn planar() {
    let arm = PlanarRR { l1: 0.7, l2: 0.45 };
    let th = [0.3, -1.2];
    let g = arm.forward_kinematics(&th);
    let m = g.to_homogeneous();
    assert!((m[(0, 3)] - (0.7 * 0.3f64.cos() + 0.45 * (0.3f64 - 1.2).cos())).abs() < 1e-14);
    let poe = arm.to_poe_chain().unwrap();
    let k = arm.kinematics(&th);
    let r = poe.kinematics(&th);
    assert!((k.body_jacobian - r.body_jacobian).norm() < 1e-12);
    assert!((k.spatial_jacobian - r.spatial_jacobian).norm() < 1e-12);
    assert!((arm.body_jacobian(&th) - r.body_jacobian).norm() < 1e-12);
}
