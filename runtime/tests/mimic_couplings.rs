//! Mimic couplings composed down chains of masters (issue 27): linear in
//! the joints on every path (`PoeTree::new`, `DynTree::new`, serde), and an
//! overflowing composition refused on every path.

use std::time::{Duration, Instant};

use screwgen::nalgebra::Vector3;
use screwgen::{DynTree, Joint, Mimic, PoeTree, Se3, TreeError, TreeFrame, TreeJoint};

/// `n` slides on one base, each after the first mimicking the one before
/// it with `multiplier` and `offset`.
fn mimic_chain(n: usize, multiplier: f64, offset: f64) -> Vec<TreeJoint<f64>> {
    (0..n)
        .map(|i| {
            let joint = TreeJoint::new(Joint::prismatic(Vector3::x()), None);
            match i {
                0 => joint,
                _ => joint.mimicking(Mimic::new(i - 1, multiplier, offset)),
            }
        })
        .collect()
}

#[test]
fn a_long_mimic_chain_resolves_in_linear_time() {
    // Listed last first: every joint's master comes after it.
    let mut joints = mimic_chain(50_000, 1.0, 0.5);
    joints.reverse();
    for joint in &mut joints {
        if let Some(mimic) = &mut joint.mimic {
            mimic.master = 49_999 - mimic.master;
        }
    }
    let frames = vec![TreeFrame::new(Some(0), Se3::identity())];
    let start = Instant::now();
    let tree = DynTree::new(joints, frames).unwrap();
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "{:?}",
        start.elapsed()
    );
    // Joint 0 is 49,999 mimics down: θ + 49,999 · 0.5.
    let x = tree.frame_poses(&[1.0])[0].translation.x;
    assert!((x - (1.0 + 49_999.0 * 0.5)).abs() < 1e-9, "{x}");
}

#[test]
fn a_mimic_loop_is_still_a_loop() {
    let mut joints = mimic_chain(3, 1.0, 0.0);
    joints[0] =
        TreeJoint::new(Joint::prismatic(Vector3::x()), None).mimicking(Mimic::new(2, 1.0, 0.0));
    joints.push(TreeJoint::new(Joint::prismatic(Vector3::x()), None));
    let frames = vec![TreeFrame::new(Some(3), Se3::identity())];
    let error = DynTree::new(joints, frames).unwrap_err();
    assert_eq!(error, TreeError::MimicLoop { index: 0 });
}

#[test]
fn composed_overflow_is_refused_on_every_path() {
    let frames = [TreeFrame::new(Some(2), Se3::identity())];
    let expected = "joint 3: its mimic coupling composed with its masters' overflows \
                    (θ = inf · θ_master + 0e0); the composed multiplier and offset must be finite";
    let joints = mimic_chain(3, 1e200, 0.0);
    let dyn_error = DynTree::new(joints.clone(), frames.to_vec()).unwrap_err();
    assert_eq!(dyn_error.to_string(), expected);
    let array: [TreeJoint<f64>; 3] = joints.try_into().unwrap();
    let poe_error = PoeTree::<f64, 1, 1, 3>::new(array, frames).unwrap_err();
    assert_eq!(poe_error, dyn_error);
    // Offsets 1e308 + 1e308.
    let offsets = mimic_chain(3, 1.0, 1e308);
    let error = DynTree::new(offsets, frames.to_vec()).unwrap_err();
    assert!(
        matches!(error, TreeError::MimicOverflow { index: 2, .. }),
        "{error}"
    );
    // Through serde (the `serde` feature, on in `cargo test --workspace`).
    #[cfg(feature = "serde")]
    through_serde(expected);
}

/// The overflowing composition refused by both deserializers, with the
/// same message as the constructors'.
#[cfg(feature = "serde")]
fn through_serde(expected: &str) {
    let json = r#"{ "joints": [
        { "type": "prismatic", "v": [1, 0, 0] },
        { "type": "prismatic", "v": [1, 0, 0], "mimic": { "joint": 0, "multiplier": 1e200 } },
        { "type": "prismatic", "v": [1, 0, 0], "mimic": { "joint": 1, "multiplier": 1e200 } }
    ], "frames": [ { "parent": 2 } ] }"#;
    let error = serde_json::from_str::<DynTree<f64>>(json)
        .unwrap_err()
        .to_string();
    assert!(error.starts_with(expected), "{error}");
    let error = serde_json::from_str::<PoeTree<f64, 1, 1, 3>>(json)
        .unwrap_err()
        .to_string();
    assert!(error.starts_with(expected), "{error}");
}
