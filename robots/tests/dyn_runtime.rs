//! The run-time evaluators with joint counts known only at run time
//! (`DynChain`, `DynTree`) against the generated code and the fixed-size
//! evaluators, on the catalog's robots.

use screwgen::nalgebra::{DMatrix, SMatrix};
use screwgen::{Chain, DynChain, DynTree, PoeChain, Tree};
use screwgen_robots::{LbrIiwa14R820, Panda, Ur10, Ur5, G1};

mod support;
use support::Sampler;

fn matches<const N: usize>(dynamic: &DMatrix<f64>, fixed: &SMatrix<f64, 6, N>) -> f64 {
    assert_eq!(dynamic.shape(), (6, N));
    (dynamic - fixed).amax()
}

/// The generated chain, its `PoeChain` as a `DynChain`, at configurations
/// within its limits: the same poses and Jacobians, limits and names.
fn chain_agrees<C: Chain<N, Scalar = f64>, const N: usize>(
    name: &str,
    generated: &C,
    fixed: PoeChain<f64, N>,
    joint_names: &[&str],
) {
    let dynamic = DynChain::from(fixed)
        .with_joint_names(joint_names.iter().map(|name| name.to_string()).collect());
    assert_eq!(dynamic.dof(), N);
    assert_eq!(dynamic.joint_names(), joint_names);
    assert_eq!(dynamic.joint_limits(), generated.joint_limits(), "{name}");
    assert_eq!(
        dynamic.joint_velocity_limits(),
        generated.joint_velocity_limits(),
        "{name}"
    );
    assert_eq!(
        dynamic.joint_effort_limits(),
        generated.joint_effort_limits(),
        "{name}"
    );
    let mut rng = Sampler::new(0x51ab);
    for _ in 0..100 {
        let theta = rng.within(&generated.joint_limits());
        let expected = generated.kinematics(&theta);
        let pose = dynamic.forward_kinematics(&theta);
        let error = (pose.to_homogeneous() - expected.pose.to_homogeneous()).amax();
        assert!(error < 1e-12, "{name}: g_e off by {error}");
        let spatial = dynamic.spatial_jacobian(&theta);
        let error = matches(&spatial, &expected.spatial_jacobian);
        assert!(error < 1e-12, "{name}: J^s off by {error}");
        let body = dynamic.body_jacobian(&theta);
        let error = matches(&body, &expected.body_jacobian);
        assert!(error < 1e-12, "{name}: J^b off by {error}");
        assert!(dynamic.within_limits(&theta));
    }
}

#[test]
fn dyn_chains_agree_with_the_generated_arms() {
    chain_agrees("UR5", &Ur5, Ur5.to_poe_chain().unwrap(), &Ur5::JOINT_NAMES);
    chain_agrees(
        "UR10",
        &Ur10,
        Ur10.to_poe_chain().unwrap(),
        &Ur10::JOINT_NAMES,
    );
    chain_agrees(
        "Panda",
        &Panda,
        Panda.to_poe_chain().unwrap(),
        &Panda::JOINT_NAMES,
    );
    let iiwa = LbrIiwa14R820;
    chain_agrees(
        "iiwa14",
        &iiwa,
        iiwa.to_poe_chain().unwrap(),
        &LbrIiwa14R820::JOINT_NAMES,
    );
}

#[test]
fn a_dyn_tree_agrees_with_the_generated_g1() {
    let dynamic = DynTree::from(G1.to_poe_tree().unwrap())
        .with_joint_names(
            G1::JOINT_NAMES
                .iter()
                .map(|name| name.to_string())
                .collect(),
        )
        .with_frame_names(
            G1::FRAME_NAMES
                .iter()
                .map(|name| name.to_string())
                .collect(),
        );
    assert_eq!(dynamic.dof(), 29);
    assert_eq!(dynamic.frame_names(), G1::FRAME_NAMES);
    assert_eq!(dynamic.joint_limits(), Tree::joint_limits(&G1));
    assert_eq!(
        dynamic.joint_velocity_limits(),
        Tree::joint_velocity_limits(&G1)
    );
    assert_eq!(
        dynamic.joint_effort_limits(),
        Tree::joint_effort_limits(&G1)
    );
    let mut rng = Sampler::new(0x61);
    for _ in 0..50 {
        let theta = rng.within(&Tree::joint_limits(&G1));
        let expected = G1.frame_kinematics(&theta);
        let poses = dynamic.frame_poses(&theta);
        let spatial = dynamic.frame_spatial_jacobians(&theta);
        let body = dynamic.frame_body_jacobians(&theta);
        assert_eq!((poses.len(), spatial.len(), body.len()), (5, 5, 5));
        for (k, frame) in expected.iter().enumerate() {
            let error = (poses[k].to_homogeneous() - frame.pose.to_homogeneous()).amax();
            assert!(error < 1e-10, "frame {k}: pose off by {error}");
            let error = matches(&spatial[k], &frame.spatial_jacobian);
            assert!(error < 1e-10, "frame {k}: J^s off by {error}");
            let error = matches(&body[k], &frame.body_jacobian);
            assert!(error < 1e-10, "frame {k}: J^b off by {error}");
        }
    }
}

#[test]
fn a_catalog_chain_written_as_json_loads_at_run_time() {
    let fixed = Panda.to_poe_chain().unwrap();
    let json = serde_json::to_string(&fixed).unwrap();
    let dynamic: DynChain<f64> = serde_json::from_str(&json).unwrap();
    let back: PoeChain<f64, 7> =
        serde_json::from_str(&serde_json::to_string(&dynamic).unwrap()).unwrap();
    let mut rng = Sampler::new(0x71);
    for _ in 0..20 {
        let theta = rng.within(&Panda.joint_limits());
        let expected = Panda.forward_kinematics(&theta).to_homogeneous();
        assert!((dynamic.forward_kinematics(&theta).to_homogeneous() - expected).amax() < 1e-12);
        assert!((back.forward_kinematics(&theta).to_homogeneous() - expected).amax() < 1e-12);
    }
    let tree = G1.to_poe_tree().unwrap();
    let json = serde_json::to_string(&tree).unwrap();
    let dynamic: DynTree<f64> = serde_json::from_str(&json).unwrap();
    let theta = rng.within(&Tree::joint_limits(&G1));
    for (found, expected) in dynamic
        .frame_poses(&theta)
        .iter()
        .zip(G1.frame_poses(&theta))
    {
        assert!((found.to_homogeneous() - expected.to_homogeneous()).amax() < 1e-10);
    }
}
