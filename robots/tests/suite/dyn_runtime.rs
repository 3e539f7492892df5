//! The run-time evaluators with joint counts known only at run time
//! (`DynChain`, `DynTree`) against the generated code and the fixed-size
//! evaluators, on the catalog's robots.

use screwgen::nalgebra::{DMatrix, SMatrix};
use screwgen::{Chain, DynChain, DynTree, PoeChain, Tree};
use screwgen_robots::{LbrIiwa14R820, Panda, Ur10, Ur5, G1};

use screwgen_testkit::Rng;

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
    let mut rng = Rng::new(0x51ab);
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
    let mut rng = Rng::new(0x61);
    for _ in 0..50 {
        let theta = rng.within(&Tree::joint_limits(&G1));
        let expected = G1.frame_kinematics(&theta);
        let poses = dynamic.frame_poses(&theta);
        let spatial = dynamic.frame_spatial_jacobians(&theta);
        let body = dynamic.frame_body_jacobians(&theta);
        assert_eq!((poses.len(), spatial.len(), body.len()), (5, 5, 5));
        for (k, frame) in expected.iter().enumerate() {
            let error = (poses[k].to_homogeneous() - frame.pose.to_homogeneous()).amax();
            assert!(error < 1e-12, "frame {k}: pose off by {error}");
            let error = matches(&spatial[k], &frame.spatial_jacobian);
            assert!(error < 1e-12, "frame {k}: J^s off by {error}");
            let error = matches(&body[k], &frame.body_jacobian);
            assert!(error < 1e-12, "frame {k}: J^b off by {error}");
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
    let mut rng = Rng::new(0x71);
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
        assert!((found.to_homogeneous() - expected.to_homogeneous()).amax() < 1e-12);
    }
}

/// The analysis on a `DynChain`'s `DMatrix` Jacobians is the fixed-size
/// analysis on the `PoeChain`'s (the same code on the same numbers: the
/// same bits).
#[test]
fn the_analysis_on_run_time_sizes_is_the_fixed_size_analysis() {
    use screwgen::nalgebra::{DVector, SVector};
    use screwgen::{
        damped_inverse_velocity, inverse_velocity, joint_torques, redundant_inverse_velocity,
        scale_to_velocity_limits, wrench_from_joint_torques, Damping, DynJacobianSvd, JacobianSvd,
    };
    let fixed = Panda.to_poe_chain().unwrap();
    let dynamic = DynChain::from(fixed);
    // Tight enough to scale every command (the catalog's Panda has none).
    let limits = [
        Some(0.05),
        None,
        Some(0.02),
        Some(0.05),
        None,
        Some(0.1),
        Some(0.05),
    ];
    let mut rng = Rng::new(0x81);
    for _ in 0..20 {
        let theta = rng.within(&Panda.joint_limits());
        let (j, dj) = (
            fixed.spatial_jacobian(&theta),
            dynamic.spatial_jacobian(&theta),
        );
        let svd = JacobianSvd::new(&j).unwrap();
        let dsvd = DynJacobianSvd::new(&dj).unwrap();
        assert_eq!(
            dsvd.singular_values().as_slice(),
            svd.singular_values().as_slice()
        );
        assert_eq!(
            dsvd.left_singular_vectors().as_slice(),
            svd.left_singular_vectors().as_slice()
        );
        assert_eq!(
            dsvd.right_singular_vectors().as_slice(),
            svd.right_singular_vectors().as_slice()
        );
        let tolerance = svd.default_tolerance();
        assert_eq!(dsvd.default_tolerance(), tolerance);
        assert_eq!(dsvd.rank(tolerance), svd.rank(tolerance));
        assert_eq!(dsvd.manipulability(), svd.manipulability());
        assert_eq!(dsvd.condition_number(), svd.condition_number());
        assert_eq!(
            dsvd.lost_directions(1e-3).count(),
            svd.lost_directions(1e-3).count()
        );
        let twist: SVector<f64, 6> = SVector::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let dtwist = DVector::from_column_slice(twist.as_slice());
        let x = svd.solve(&twist, tolerance).unwrap();
        assert_eq!(
            dsvd.solve(&dtwist, tolerance).unwrap().as_slice(),
            x.as_slice()
        );
        // The oracle for the least-norm solve: it reproduces the twist.
        assert!((j * x - twist).norm() < 1e-9);
        let damped = damped_inverse_velocity(&j, &twist, &Damping::default()).unwrap();
        let ddamped = damped_inverse_velocity(&dj, &dtwist, &Damping::default()).unwrap();
        assert_eq!(
            ddamped.joint_velocity.as_slice(),
            damped.joint_velocity.as_slice()
        );
        assert_eq!(ddamped.damping, damped.damping);
        let z: SVector<f64, 7> = SVector::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let dz = DVector::from_column_slice(z.as_slice());
        let redundant = redundant_inverse_velocity(&j, &twist, &Damping::default(), &z).unwrap();
        let dredundant =
            redundant_inverse_velocity(&dj, &dtwist, &Damping::default(), &dz).unwrap();
        assert_eq!(
            dredundant.joint_velocity.as_slice(),
            redundant.joint_velocity.as_slice()
        );
        let projected = dsvd.project_to_null_space(&dz, tolerance);
        assert!(
            (&dj * &projected).norm() < 1e-12,
            "null-space motion moves the tool"
        );
        let limited = scale_to_velocity_limits(&redundant.joint_velocity, &limits).unwrap();
        let dlimits = limits.to_vec();
        let dlimited = scale_to_velocity_limits(&dredundant.joint_velocity, &dlimits).unwrap();
        assert!(limited.scale < 1.0);
        assert_eq!(
            dlimited.joint_velocity.as_slice(),
            limited.joint_velocity.as_slice()
        );
        assert_eq!(dlimited.scale, limited.scale);
        let torques = joint_torques(&j, &twist);
        assert_eq!(joint_torques(&dj, &dtwist).as_slice(), torques.as_slice());
        let wrench = wrench_from_joint_torques(&j, &torques).unwrap();
        let dtorques = DVector::from_column_slice(torques.as_slice());
        assert_eq!(
            wrench_from_joint_torques(&dj, &dtorques)
                .unwrap()
                .as_slice(),
            wrench.as_slice()
        );
    }
    // The square case: a 6-joint arm.
    let fixed = Ur5.to_poe_chain().unwrap();
    let dynamic = DynChain::from(fixed);
    let theta = rng.within(&Ur5.joint_limits());
    let twist = SVector::<f64, 6>::new(0.1, 0.0, -0.1, 0.0, 0.2, 0.0);
    let x = inverse_velocity(&fixed.body_jacobian(&theta), &twist).unwrap();
    let dx = inverse_velocity(
        &dynamic.body_jacobian(&theta),
        &DVector::from_column_slice(twist.as_slice()),
    )
    .unwrap();
    assert_eq!(dx.as_slice(), x.as_slice());
    // Limits of the wrong length are an error, not a silent zip.
    let error = scale_to_velocity_limits(&dx, &[Some(1.0); 5]).unwrap_err();
    assert_eq!(
        error.to_string(),
        "velocity limits: expected 6 entries, found 5"
    );
}
