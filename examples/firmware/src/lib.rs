//! The arms of the firmware example and the entry points whose code size the
//! performance page (docs/performance.md) reports: `f32` UR5 and Panda generated from the catalog's URDFs,
//! the UR5 with its dynamics.
//!
//! `#![no_std]`, no allocator; sin/cos through `libm` (one `sincosf` per joint).
#![no_std]

use core::f32::consts::{FRAC_PI_2, PI};

use screwgen::nalgebra::{SVector, Vector3};
use screwgen::{AnalyticIk, Chain, Dynamics, IkSolutions, PoseAndJacobians, Se3};

mod arms;

pub use arms::{Panda, Ur5};

/// `Ur5.kinematics(theta)` behind a symbol of its own, so its code can be
/// measured (`arm-none-eabi-nm -S`) and disassembled.
#[inline(never)]
#[no_mangle]
pub fn ur5_kinematics(theta: &[f32; 6]) -> PoseAndJacobians<f32, 6> {
    Ur5.kinematics(theta)
}

/// `Panda.kinematics(theta)` behind a symbol of its own.
#[inline(never)]
#[no_mangle]
pub fn panda_kinematics(theta: &[f32; 7]) -> PoseAndJacobians<f32, 7> {
    Panda.kinematics(theta)
}

/// `Ur5.analytic_ik(target, &[])` (every closed-form solution) behind a
/// symbol of its own.
#[inline(never)]
#[no_mangle]
pub fn ur5_analytic_ik(target: &Se3<f32>) -> IkSolutions<f32, 6> {
    Ur5.analytic_ik(target, &[])
}

/// `Ur5.gravity_torques(theta, gravity)` (g(θ), N·m) behind a symbol of its own.
#[inline(never)]
#[no_mangle]
pub fn ur5_gravity_torques(theta: &[f32; 6], gravity: &Vector3<f32>) -> SVector<f32, 6> {
    Ur5.gravity_torques(theta, gravity)
}

/// `Ur5.inverse_dynamics(theta, theta_dot, theta_ddot, gravity)`
/// (τ = M θ̈ + C θ̇ + g, N·m) behind a symbol of its own.
#[inline(never)]
#[no_mangle]
pub fn ur5_inverse_dynamics(
    theta: &[f32; 6],
    theta_dot: &[f32; 6],
    theta_ddot: &[f32; 6],
    gravity: &Vector3<f32>,
) -> SVector<f32, 6> {
    Ur5.inverse_dynamics(theta, theta_dot, theta_ddot, gravity)
}

/// The UR5 configurations the example evaluates (radians).
pub const UR5_CONFIGURATIONS: [[f32; 6]; 4] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.1, -0.5, 0.9, 0.2, 1.1, -0.3],
    [-2.7, 1.3, -2.2, 3.0, -0.8, 5.9],
    [FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, PI],
];

/// The Panda configurations the example evaluates (radians, within its limits).
pub const PANDA_CONFIGURATIONS: [[f32; 7]; 3] = [
    [0.0, 0.0, 0.0, -1.5, 0.0, 1.6, 0.8],
    [0.4, -0.6, 0.3, -2.2, 0.5, 2.1, -1.2],
    [-2.5, 1.5, -2.0, -0.3, 2.6, 3.5, 2.5],
];

/// The inverse kinematics problem: reach the UR5 pose at `IK_TARGET` from `IK_START`.
pub const IK_TARGET: [f32; 6] = [0.3, -1.1, 1.4, -0.6, 1.2, 0.4];
/// The seed of the solver.
pub const IK_START: [f32; 6] = [0.0, -1.0, 1.0, 0.0, 1.0, 0.0];

/// The closed-form inverse kinematics problems: the UR5 poses of these
/// configurations (radians; none at a singularity), all of whose solutions
/// the example prints.
pub const ANALYTIC_IK_CONFIGURATIONS: [[f32; 6]; 3] =
    [UR5_CONFIGURATIONS[1], UR5_CONFIGURATIONS[2], IK_TARGET];

/// ... and one out of reach: the orientation of `UR5_CONFIGURATIONS[1]`'s
/// pose at this position (metres; 1.28 m from the shoulder, whose reach is
/// about 0.95 m), whose solutions are least-squares ones.
pub const ANALYTIC_IK_OUT_OF_REACH: [f32; 3] = [1.1, 0.4, 0.6];

/// The joint velocities (rad/s, within the UR5's 3.15 rad/s) the example's
/// inverse dynamics uses at `UR5_CONFIGURATIONS[k]`.
pub const UR5_VELOCITIES: [[f32; 6]; 4] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.5, -1.2, 2.0, 0.3, -0.7, 3.1],
    [-3.0, 2.5, -1.5, 1.0, 2.2, -0.4],
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
];

/// The joint accelerations (rad/s²) at `UR5_CONFIGURATIONS[k]`.
pub const UR5_ACCELERATIONS: [[f32; 6]; 4] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [2.0, -4.0, 6.0, -1.0, 3.0, -8.0],
    [-9.0, 5.0, 7.5, -3.0, 10.0, 1.0],
    [-1.0, 2.0, -3.0, 4.0, -5.0, 6.0],
];

/// The acceleration of gravity in the UR5's base frame (m/s²) at
/// `UR5_CONFIGURATIONS[k]`: upright three times, then mounted on a wall
/// (its base z axis horizontal).
pub const UR5_GRAVITIES: [[f32; 3]; 4] = [
    [0.0, 0.0, -9.81],
    [0.0, 0.0, -9.81],
    [0.0, 0.0, -9.81],
    [-9.81, 0.0, 0.0],
];
