//! `velocity_limit` and `effort_limit` through the derive: in the attribute
//! (constants and fields, chains and trees) and in TOML files (a chain, and
//! a tree whose mimic joints bound their masters' rates). Each generated
//! `joint_velocity_limits()` and `joint_effort_limits()` is compared with
//! the arrays worked out by hand from the description, and with those of
//! `to_poe_chain()` / `to_poe_tree()`, the run-time evaluators' own rule.

use screwgen::nalgebra::Vector4;
use screwgen::{scale_to_velocity_limits, Chain, ChainError, Kinematics, Tree};

/// Limits of every kind: constant, a field, arithmetic of a field, none.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], limits = [-2.9, 2.9], velocity_limit = 2.175, effort_limit = 87),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.333], velocity_limit = v_max),
    prismatic(v = [1, 0, 0], effort_limit = 2 * f_max),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.5]),
    g0(translation = [0, 0, 0.6]),
)]
struct Limited {
    v_max: f64,
    f_max: f64,
}

/// No velocity or effort limit anywhere: the trait's defaults.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], limits = [-1, 1]),
    prismatic(v = [0, 0, 1]),
)]
struct Unbounded;

#[derive(Kinematics)]
#[chain(
    scalar = f32,
    revolute(omega = [0, 0, 1], q = [0, 0, 0], velocity_limit = 3.15),
    prismatic(v = [0, 0, -1], velocity_limit = 0.25, effort_limit = 400),
)]
struct Scara;

#[derive(Kinematics)]
#[chain(file = "fixtures/limited_arm.toml")]
struct LimitedFromToml;

#[derive(Kinematics)]
#[chain(file = "fixtures/limited_tree.toml")]
struct LimitedTree;

/// A tree written in the attribute: a waist and two arms, one limit a field.
#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0], velocity_limit = 1.0, effort_limit = 300),
    revolute(name = "left", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 1], velocity_limit = left_rate),
    revolute(name = "right", parent = "waist", omega = [0, 1, 0], q = [0, -0.2, 1], effort_limit = 40),
    frame(name = "left_hand", parent = "left", g0(translation = [0.5, 0.2, 1])),
    frame(name = "right_hand", parent = "right", g0(translation = [0.5, -0.2, 1])),
)]
struct TwoArms {
    left_rate: f64,
}

#[test]
fn attribute_chain_limits_are_the_written_values_and_the_fields() {
    let arm = Limited {
        v_max: 1.25,
        f_max: 30.0,
    };
    let velocity = [Some(2.175), Some(1.25), None, None];
    let effort = [Some(87.0), None, Some(60.0), None];
    assert_eq!(arm.joint_velocity_limits(), velocity);
    assert_eq!(arm.joint_effort_limits(), effort);
    let poe = arm.to_poe_chain().unwrap();
    assert_eq!(poe.joint_velocity_limits(), velocity);
    assert_eq!(poe.joint_effort_limits(), effort);
    assert_eq!(poe.joint_limits(), arm.joint_limits());
    // A field read at run time: a new value, new limits.
    let faster = Limited {
        v_max: 3.0,
        f_max: 0.5,
    };
    assert_eq!(faster.joint_velocity_limits()[1], Some(3.0));
    assert_eq!(faster.joint_effort_limits()[2], Some(1.0));
}

#[test]
fn a_field_that_is_not_positive_is_refused_by_to_poe_chain() {
    let arm = Limited {
        v_max: -1.0,
        f_max: 30.0,
    };
    assert_eq!(
        arm.to_poe_chain().unwrap_err(),
        ChainError::NonPositiveLimit {
            index: 1,
            key: "velocity_limit",
            value: -1.0
        }
    );
}

#[test]
fn a_chain_without_limits_is_unbounded() {
    assert_eq!(Unbounded.joint_velocity_limits(), [None, None]);
    assert_eq!(Unbounded.joint_effort_limits(), [None, None]);
    assert_eq!(Unbounded.joint_limits(), [Some([-1.0, 1.0]), None]);
}

#[test]
fn f32_chains_carry_f32_limits() {
    assert_eq!(Scara.joint_velocity_limits(), [Some(3.15f32), Some(0.25)]);
    assert_eq!(Scara.joint_effort_limits(), [None, Some(400.0f32)]);
    let poe = Scara.to_poe_chain().unwrap();
    assert_eq!(poe.joint_velocity_limits(), Scara.joint_velocity_limits());
    assert_eq!(poe.joint_effort_limits(), Scara.joint_effort_limits());
}

#[test]
fn toml_chain_limits_are_the_files() {
    let velocity = [Some(2.175), Some(2.61), None];
    let effort = [Some(87.0), None, Some(150.0)];
    assert_eq!(LimitedFromToml.joint_velocity_limits(), velocity);
    assert_eq!(LimitedFromToml.joint_effort_limits(), effort);
    let poe = LimitedFromToml.to_poe_chain().unwrap();
    assert_eq!(poe.joint_velocity_limits(), velocity);
    assert_eq!(poe.joint_effort_limits(), effort);
}

#[test]
fn toml_tree_folds_mimic_velocity_limits_into_their_masters() {
    // θ = [waist, left_shoulder, left_wrist, gripper], worked out from the
    // file: the waist keeps its 2.0 (its mimic `idler` has multiplier 0);
    // the left shoulder min(1.5, 2.4 / |−2|); the left wrist has no limit of
    // its own, its mimic gives 2.0 / 4; the gripper min(0.1, 0.3 / 0.5).
    let velocity = [Some(2.0), Some(1.2), Some(0.5), Some(0.1)];
    // Effort limits are each actuator's own: mimics' are not folded.
    let effort = [Some(100.0), Some(80.0), None, Some(20.0)];
    assert_eq!(Tree::joint_velocity_limits(&LimitedTree), velocity);
    assert_eq!(Tree::joint_effort_limits(&LimitedTree), effort);
    let poe = LimitedTree.to_poe_tree().unwrap();
    assert_eq!(Tree::joint_velocity_limits(&poe), velocity);
    assert_eq!(Tree::joint_effort_limits(&poe), effort);
    // Every joint carries its own numbers, the mimics' included.
    let carried: Vec<(Option<f64>, Option<f64>)> = (poe.joints().iter())
        .map(|tree_joint| {
            (
                tree_joint.joint.velocity_limit,
                tree_joint.joint.effort_limit,
            )
        })
        .collect();
    assert_eq!(
        carried,
        [
            (Some(2.0), Some(100.0)),
            (Some(1.5), Some(80.0)),
            (None, None),
            (Some(2.4), Some(60.0)),
            (Some(2.0), Some(50.0)),
            (Some(0.1), Some(20.0)),
            (Some(0.3), None),
            (Some(0.001), None),
        ]
    );
}

#[test]
fn toml_tree_limits_keep_a_scaled_command_within_every_mimic() {
    // The right wrist turns at 4 θ̇_2: the scaled command keeps it within
    // its own 2 rad/s.
    let command = Vector4::new(0.0, 0.6, 1.0, 0.05);
    let limited =
        scale_to_velocity_limits(&command, &Tree::joint_velocity_limits(&LimitedTree)).unwrap();
    let right_wrist_rate = 4.0 * limited.joint_velocity[2];
    assert!((right_wrist_rate.abs() - 2.0).abs() < 1e-12);
    assert!((limited.scale - 0.5).abs() < 1e-15);
}

#[test]
fn attribute_tree_limits_are_the_independent_joints() {
    let arms = TwoArms { left_rate: 0.75 };
    let velocity = [Some(1.0), Some(0.75), None];
    let effort = [Some(300.0), None, Some(40.0)];
    assert_eq!(Tree::joint_velocity_limits(&arms), velocity);
    assert_eq!(Tree::joint_effort_limits(&arms), effort);
    let poe = arms.to_poe_tree().unwrap();
    assert_eq!(Tree::joint_velocity_limits(&poe), velocity);
    assert_eq!(Tree::joint_effort_limits(&poe), effort);
}
