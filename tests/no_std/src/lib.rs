//! A firmware-style consumer of screwgen: `#![no_std]`, no allocator, `f32`,
//! sin/cos from `libm`. CI checks it for `thumbv7em-none-eabihf` (a Cortex-M4F).
#![no_std]
#![deny(warnings)]

use screwgen::nalgebra::SMatrix;
use screwgen::{Chain, Kinematics, Se3};

/// A SCARA-style arm in f32 (lengths in metres).
#[derive(Kinematics)]
#[chain(
    scalar = f32,
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "shoulder", limits = [-2.5, 2.5]),
    revolute(omega = [0, 0, 1], q = [a1, 0, 0], name = "elbow"),
    prismatic(v = [0, 0, -1], name = "quill"),
    revolute(omega = [0, 0, -1], q = [a1 + a2, 0, 0], name = "wrist"),
    g0(rotation = [[1, 0, 0], [0, -1, 0], [0, 0, -1]], translation = [a1 + a2, 0, d0]),
)]
pub struct Scara {
    /// Inner link length.
    pub a1: f32,
    /// Outer link length.
    pub a2: f32,
    /// Height of the tool flange at θ = 0.
    pub d0: f32,
}

/// The arm of this firmware.
pub const ARM: Scara = Scara {
    a1: 0.325,
    a2: 0.275,
    d0: 0.2,
};

/// Tool pose and spatial Jacobian, as a control loop would ask for them.
pub fn control_step(theta: &[f32; 4]) -> (Se3<f32>, SMatrix<f32, 6, 4>) {
    let all = ARM.kinematics(theta);
    (all.pose, all.spatial_jacobian)
}

/// The run-time evaluator works without a heap too.
pub fn reference_pose(theta: &[f32; 4]) -> Option<Se3<f32>> {
    ARM.to_poe_chain()
        .ok()
        .map(|chain| chain.forward_kinematics(theta))
}
