//! Generated code is warning-free: every lint denied, rustc's and clippy's.
#![deny(warnings, clippy::all)]

use screwgen::{Chain, Kinematics, Tree};

/// A UR5-like chain with parameters, a helical and a prismatic joint.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "base", limits = [-6.28, 6.28], velocity_limit = 3.15, effort_limit = 150),
    revolute(omega = [0, -1, 0], q = [0, 0, d1]),
    helical(omega = [0, 1, 0], q = [a2, 0, d1], pitch = 0.01),
    prismatic(v = [1, 0, 0]),
    revolute(omega = [0.6, 0.8, 0], q = [a2 / 2, 0, d1 * 2 - 0.1]),
    g0(rotation = [[-1, 0, 0], [0, 0, 1], [0, 1, 0]], translation = [a2, 0.1, d1]),
)]
pub struct Arm {
    /// Shoulder height.
    pub d1: f64,
    /// Upper arm length.
    pub a2: f64,
}

/// An f32 arm.
#[derive(Kinematics)]
#[chain(scalar = f32, revolute(omega = [0, 0, 1], q = [0.1, 0, 0]), g0(translation = [0.2, 0, 0]))]
pub struct Small;

/// A tree with mimic joints (multiplier −1, and 2 with an offset: its own
/// `sin_cos`), a fixed joint with a leftover mimic, and a frame on the base.
#[derive(Kinematics)]
#[chain(
    urdf = "ui/fixtures/tree.urdf",
    base = "base",
    frames = ["pad", "right", "follower", "side", "base"]
)]
pub struct Fixture;

/// A tree in the attribute, with a field, in f32.
#[derive(Kinematics)]
#[chain(
    scalar = f32,
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0], effort_limit = 40),
    prismatic(name = "slide", parent = "waist", v = [1, 0, 0], velocity_limit = reach * 2),
    frame(name = "tip", parent = "slide", g0(translation = [reach, 0, 0])),
    frame(name = "floor"),
)]
pub struct Slider {
    /// The reach.
    pub reach: f32,
}

/// Every struct and the methods a user calls first, used (the test calls it).
pub fn run() {
    let _ = Fixture.frame_kinematics(&[0.1, 0.2, 0.3]);
    let _ = Fixture.frame_poses(&[0.1, 0.2, 0.3]);
    let _ = Fixture::FRAME_NAMES;
    let _ = Fixture.to_poe_tree();
    let _ = Slider { reach: 0.5 }.frame_kinematics(&[0.1, 0.2]);
    let _ = Tree::joint_velocity_limits(&Slider { reach: 0.5 });
    let _ = Tree::joint_effort_limits(&Slider { reach: 0.5 });
    let arm = Arm {
        d1: 0.089,
        a2: 0.425,
    };
    let theta = [0.1, 0.2, 0.3, 0.4, 0.5];
    let _ = arm.kinematics(&theta);
    let _ = arm.forward_kinematics(&theta);
    let _ = arm.spatial_jacobian(&theta);
    let _ = arm.body_jacobian(&theta);
    let _ = Arm::JOINT_NAMES;
    let _ = arm.joint_velocity_limits();
    let _ = arm.joint_effort_limits();
    let _ = Small.forward_kinematics(&[0.5]);
}
