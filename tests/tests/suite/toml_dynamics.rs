//! `#[chain(file = "...toml", dynamics)]`: the joints' `mass`, `com`,
//! `inertia` and `armature` keys of a TOML description, for chains and
//! trees. The chain equals its attribute twin (the same numbers); the tree
//! equals its run-time `PoeTree` (`to_poe_tree()`, built from the same
//! file's bodies); both to 1e-12 at random inputs.
#![deny(warnings)]

use screwgen::nalgebra::Vector3;
use screwgen::{Dynamics, Kinematics};
use screwgen_testkit::Rng;

#[derive(Kinematics)]
#[chain(file = "fixtures/dynamics_arm.toml", dynamics)]
struct FromToml;

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], mass = 3.5, com = [0.2, 0.01, 0.1],
             inertia = [[0.02, 0.001, 0], [0.001, 0.03, 0.002], [0, 0.002, 0.025]], armature = 0.1),
    revolute(omega = [0, 0, 1], q = [0.4, 0, 0], mass = 2.0, com = [0.55, 0.0, 0.15],
             inertia = [[0.01, 0, 0], [0, 0.012, 0], [0, 0, 0.008]]),
    prismatic(v = [0, 0, -1], mass = 0.8, com = [0.7, 0, 0.1],
              inertia = [[0.004, 0, 0], [0, 0.004, 0], [0, 0, 0.001]]),
    helical(omega = [0, 0, 1], q = [0.7, 0, 0], pitch = 0.01, mass = 0.3, com = [0.7, 0.02, 0.05],
            armature = 0.02),
    g0(translation = [0.7, 0, 0]),
    dynamics,
)]
struct FromAttribute;

#[derive(Kinematics)]
#[chain(file = "fixtures/dynamics_tree.toml", dynamics)]
struct TomlTree;

/// Equal to 1e-12 of the larger of 1 and the reference's largest entry.
#[track_caller]
fn close(found: &[f64], expected: &[f64], what: &str) {
    screwgen_testkit::assert_relative(found, expected, 1e-12, what);
}

#[test]
fn a_toml_chain_carries_its_bodies() {
    let mut random = Rng::new(7);
    for _ in 0..20 {
        let mut draw = |scale: f64| random.array::<4>(-scale, scale);
        let (th, thd, thdd) = (draw(2.0), draw(2.0), draw(3.0));
        let g = Vector3::new(0.3, -0.4, -9.8);
        close(
            FromToml.inverse_dynamics(&th, &thd, &thdd, &g).as_slice(),
            FromAttribute
                .inverse_dynamics(&th, &thd, &thdd, &g)
                .as_slice(),
            "τ",
        );
        close(
            FromToml.mass_matrix(&th).as_slice(),
            FromAttribute.mass_matrix(&th).as_slice(),
            "M",
        );
        let runtime = FromToml.to_poe_chain().unwrap();
        close(
            FromToml.gravity_torques(&th, &g).as_slice(),
            runtime.gravity_torques(&th, &g).as_slice(),
            "g",
        );
    }
    // The armature reaches M's diagonal: joint 4's rotor and its body.
    let m = FromToml.mass_matrix(&[0.0; 4]);
    assert!(m[(3, 3)] > 0.02);
}

#[test]
fn a_toml_tree_carries_its_bodies() {
    assert_eq!(
        TomlTree::JOINT_NAMES,
        ["waist", "left_shoulder", "right_slide"]
    );
    let reference = TomlTree.to_poe_tree().unwrap();
    let mut random = Rng::new(8);
    for _ in 0..20 {
        let mut draw = |scale: f64| random.array::<3>(-scale, scale);
        let (th, thd, thdd, tau) = (draw(2.0), draw(2.0), draw(3.0), draw(10.0));
        let g = Vector3::new(0.0, 0.5, -9.8);
        close(
            TomlTree.inverse_dynamics(&th, &thd, &thdd, &g).as_slice(),
            reference.inverse_dynamics(&th, &thd, &thdd, &g).as_slice(),
            "τ",
        );
        close(
            TomlTree.mass_matrix(&th).as_slice(),
            reference.mass_matrix(&th).as_slice(),
            "M",
        );
        close(
            TomlTree.bias_torques(&th, &thd, &g).as_slice(),
            reference.bias_torques(&th, &thd, &g).as_slice(),
            "bias",
        );
        let found = TomlTree.forward_dynamics(&th, &thd, &tau, &g).unwrap();
        let expected = reference.forward_dynamics(&th, &thd, &tau, &g).unwrap();
        assert!((found - expected).amax() <= 1e-9 * expected.amax().max(1.0));
    }
    // The slide's armature and mass: M_33 = 0.7 + 0.3 wherever the tree is.
    let m = TomlTree.mass_matrix(&[0.4, -0.3, 0.1]);
    assert!((m[(2, 2)] - 1.0).abs() < 1e-12);
}
