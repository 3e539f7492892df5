//! Generated code against the run-time loop evaluator on seeded random chains
//! (from `build.rs`) mixing revolute, prismatic and helical joints, general and
//! axis-aligned axes, and parameters; configurations and parameters drawn by
//! proptest.

use proptest::prelude::*;
use screwgen::nalgebra::Vector3;
use screwgen::{
    forward_kinematics_batch_with, spatial_jacobian_batch_with, Chain, PoeChain, Se3, SimdLevel,
};

use crate::random::*;

fn assert_same<const N: usize>(
    name: &str,
    generated: &impl Chain<N, Scalar = f64>,
    reference: &PoeChain<f64, N>,
    theta: &[f64; N],
) {
    let (g, r) = (generated.kinematics(theta), reference.kinematics(theta));
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
    let pose = |x: &Se3<f64>| x.to_homogeneous();
    let tool_point = Vector3::new(0.1, -0.2, 0.3);
    for (what, found, expected) in [
        (
            "pose",
            pose(&g.pose).as_slice().to_vec(),
            pose(&r.pose).as_slice().to_vec(),
        ),
        (
            "pose alone",
            pose(&generated.forward_kinematics(theta))
                .as_slice()
                .to_vec(),
            pose(&r.pose).as_slice().to_vec(),
        ),
        (
            "J^s",
            g.spatial_jacobian.as_slice().to_vec(),
            r.spatial_jacobian.as_slice().to_vec(),
        ),
        (
            "J^s alone",
            generated.spatial_jacobian(theta).as_slice().to_vec(),
            r.spatial_jacobian.as_slice().to_vec(),
        ),
        (
            "J^b",
            g.body_jacobian.as_slice().to_vec(),
            r.body_jacobian.as_slice().to_vec(),
        ),
        (
            "J^b alone",
            generated.body_jacobian(theta).as_slice().to_vec(),
            r.body_jacobian.as_slice().to_vec(),
        ),
        (
            "hybrid Jacobian of a tool point",
            generated
                .hybrid_jacobian(theta, &tool_point)
                .as_slice()
                .to_vec(),
            reference
                .hybrid_jacobian(theta, &tool_point)
                .as_slice()
                .to_vec(),
        ),
        (
            "point Jacobian of a tool point",
            generated
                .point_jacobian(theta, &tool_point)
                .as_slice()
                .to_vec(),
            reference
                .point_jacobian(theta, &tool_point)
                .as_slice()
                .to_vec(),
        ),
    ] {
        for (i, (a, b)) in found.iter().zip(&expected).enumerate() {
            assert!(
                close(*a, *b),
                "{name}: {what}[{i}] = {a}, the evaluator says {b} at θ = {theta:?}"
            );
        }
    }
}

/// The lane code (the batch API at every lane width this CPU runs, and `f64`
/// as one lane) against the scalar code.
fn assert_lanes_agree<const N: usize>(
    name: &str,
    chain: &(impl Chain<N, Scalar = f64> + screwgen::LaneChain<N>),
    thetas: &[[f64; N]],
) {
    let levels = [
        Some(SimdLevel::PORTABLE),
        SimdLevel::avx2(),
        SimdLevel::avx512(),
    ];
    for level in levels.into_iter().flatten() {
        assert_level_agrees(name, level, chain, thetas);
    }
}

fn assert_level_agrees<const N: usize>(
    name: &str,
    level: SimdLevel,
    chain: &(impl Chain<N, Scalar = f64> + screwgen::LaneChain<N>),
    thetas: &[[f64; N]],
) {
    let mut poses = vec![Se3::identity(); thetas.len()];
    let mut jacobians = vec![screwgen::nalgebra::SMatrix::<f64, 6, N>::zeros(); thetas.len()];
    forward_kinematics_batch_with(level, chain, thetas, &mut poses).unwrap();
    spatial_jacobian_batch_with(level, chain, thetas, &mut jacobians).unwrap();
    for (k, theta) in thetas.iter().enumerate() {
        let pose = chain.forward_kinematics(theta);
        let one_lane = chain.forward_kinematics_lanes(theta);
        let error = (poses[k].to_homogeneous() - pose.to_homogeneous())
            .amax()
            .max((jacobians[k] - chain.spatial_jacobian(theta)).amax())
            .max((one_lane.rotation - pose.rotation).amax())
            .max((chain.body_jacobian_lanes(theta) - chain.body_jacobian(theta)).amax());
        assert!(
            error < 1e-13,
            "{name} at {}: lanes differ by {error} at θ = {theta:?}",
            level.name()
        );
    }
}

macro_rules! check {
    ($chain:ident, $dof:literal) => {{
        proptest!(ProptestConfig::with_cases(48), |(
            theta in proptest::collection::vec(-3.2f64..3.2, $dof),
            a in 0.05f64..1.0,
            b in 0.05f64..1.0,
        )| {
            let chain = $chain { a, b };
            let theta: [f64; $dof] = theta.try_into().unwrap();
            assert_same(stringify!($chain), &chain, &$chain::reference(&chain), &theta);
            let shifted: [f64; $dof] = core::array::from_fn(|i| theta[i] * 0.7 - 0.3);
            let doubled: [f64; $dof] = core::array::from_fn(|i| theta[i] * 1.9);
            assert_lanes_agree(stringify!($chain), &chain, &[theta, shifted, doubled, theta, shifted]);
        });
    }};
}

#[test]
fn generated_code_equals_the_runtime_evaluator_on_random_chains() {
    for_each_random_chain!(check);
}
