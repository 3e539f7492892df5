//! Numerical inverse kinematics on a `DynChain` (joint count known at run
//! time) against the same arm's `PoeChain`: the same solver, so the same
//! answers to the bit, statuses and counts, on the catalog's arms.

use screwgen::{so3_log, solve_ik, Chain, DynChain, IkMethod, IkOptions, PoeChain};
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, PlanarRR, StanfordArm, Ur10, Ur5};

use screwgen_testkit::Rng;

/// For each method, 20 targets (poses of configurations within the limits)
/// each from another such guess, and 5 with a budget too small to converge:
/// the `DynChain` answers exactly as the `PoeChain`; a converged answer
/// reaches its target (checked with the `PoeChain`'s forward kinematics).
fn dyn_ik_agrees<const N: usize>(name: &str, fixed: PoeChain<f64, N>) {
    let dynamic = DynChain::from(fixed);
    let limits = fixed.joint_limits();
    let mut rng = Rng::new(0x1c);
    for method in [
        IkMethod::LevenbergMarquardt,
        IkMethod::NewtonRaphsonBody,
        IkMethod::NewtonRaphsonSpace,
    ] {
        let mut converged = 0;
        for round in 0..25 {
            let target = fixed.forward_kinematics(&rng.within(&limits));
            let guess = rng.within(&limits);
            let options = if round < 20 {
                IkOptions {
                    method,
                    ..IkOptions::default()
                }
            } else {
                IkOptions {
                    method,
                    max_iterations: 2,
                    ..IkOptions::default()
                }
            };
            let expected = solve_ik(&fixed, &target, &guess, &options).unwrap();
            let found = dynamic.solve_ik(&target, &guess, &options).unwrap();
            assert_eq!(found.theta, expected.theta, "{name} {method:?} {round}");
            assert_eq!(found.status, expected.status, "{name} {method:?} {round}");
            assert_eq!(found.position_error, expected.position_error);
            assert_eq!(found.orientation_error, expected.orientation_error);
            assert_eq!(found.iterations, expected.iterations);
            assert_eq!(found.restarts, expected.restarts);
            if found.status.is_converged() {
                let reached = fixed.forward_kinematics(&expected.theta);
                let position = (reached.translation - target.translation).norm();
                let angle = so3_log(&(reached.rotation.transpose() * target.rotation)).norm();
                assert!(
                    position <= 1e-6 && angle <= 1e-6,
                    "{name}: {position}, {angle}"
                );
                assert!(dynamic.within_limits(&found.theta));
                converged += 1;
            }
        }
        // Levenberg-Marquardt with restarts solves every reachable target.
        if method == IkMethod::LevenbergMarquardt {
            assert_eq!(converged, 20, "{name}");
        }
    }
}

#[test]
fn dyn_chain_ik_is_the_poe_chain_ik_on_the_catalog_arms() {
    dyn_ik_agrees("UR5", Ur5.to_poe_chain().unwrap());
    dyn_ik_agrees("UR10", Ur10.to_poe_chain().unwrap());
    dyn_ik_agrees("Panda", Panda.to_poe_chain().unwrap());
    dyn_ik_agrees("iiwa14", LbrIiwa14R820.to_poe_chain().unwrap());
    dyn_ik_agrees(
        "Stanford",
        StanfordArm { l0: 1.0, l1: 0.5 }.to_poe_chain().unwrap(),
    );
    dyn_ik_agrees("Cobra", CobraS600.to_poe_chain().unwrap());
    dyn_ik_agrees(
        "planar RR",
        PlanarRR { l1: 1.0, l2: 0.5 }.to_poe_chain().unwrap(),
    );
}
