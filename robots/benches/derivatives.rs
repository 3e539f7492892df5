//! The generated Jacobian derivatives against the sin/cos floor.
//!
//! `cargo bench -p screwgen-robots --bench derivatives` times, for UR5 and
//! Panda, on the same 1024 configurations (within the joint limits, with
//! joint rates in [−1, 1] rad/s):
//! - `floor`: N `f64::sin_cos` calls;
//! - `generated/spatial_jacobian_derivative` (target ≤ 1.5 × floor);
//! - `generated/spatial_jacobian_and_derivative`, J^s and J̇^s together
//!   (target ≤ 1.6 × floor);
//! - `generated/spatial_acceleration_bias`, J̇^s θ̇;
//! - `generated/spatial_jacobian_hessian` (UR5 only), all ∂J^s/∂θ_k;
//! - `evaluator/spatial_jacobian_derivative`, the trait default on
//!   `PoeChain`.
//!
//! The generated functions' operation counts are in their docs (and in
//! `codegen/tests/expanded/ur5_urdf_builder.rs`).

use std::hint::black_box;

use criterion::{Criterion, Throughput};
use screwgen::{Chain, PoeChain};
use screwgen_robots::{Panda, Ur5};

use screwgen_testkit::Rng;

const BATCH: usize = 1024;

/// (θ, θ̇) pairs: θ within the joint limits, θ̇ in [−1, 1] (fixed seed).
fn inputs<const N: usize>(chain: &PoeChain<f64, N>) -> Vec<([f64; N], [f64; N])> {
    let mut rng = Rng::new(0x2545_f491_4f6c_dd1d);
    let limits = chain.joint_limits();
    let unit = [Some([-1.0, 1.0]); N];
    (0..BATCH)
        .map(|_| (rng.within(&limits), rng.within(&unit)))
        .collect()
}

fn bench_robot<const N: usize, R: Chain<N, Scalar = f64>>(
    c: &mut Criterion,
    name: &str,
    robot: &R,
    evaluator: &PoeChain<f64, N>,
    hessian: bool,
) {
    let inputs = inputs(evaluator);
    let mut group = c.benchmark_group(format!("{name} derivatives"));
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("floor", |b| {
        b.iter(|| {
            for (theta, _) in &inputs {
                for &angle in black_box(theta) {
                    black_box(angle.sin_cos());
                }
            }
        })
    });
    group.bench_function("generated/spatial_jacobian_derivative", |b| {
        b.iter(|| {
            for (theta, rates) in &inputs {
                black_box(robot.spatial_jacobian_derivative(black_box(theta), black_box(rates)));
            }
        })
    });
    group.bench_function("generated/spatial_jacobian_and_derivative", |b| {
        b.iter(|| {
            for (theta, rates) in &inputs {
                black_box(
                    robot.spatial_jacobian_and_derivative(black_box(theta), black_box(rates)),
                );
            }
        })
    });
    group.bench_function("generated/spatial_acceleration_bias", |b| {
        b.iter(|| {
            for (theta, rates) in &inputs {
                black_box(robot.spatial_acceleration_bias(black_box(theta), black_box(rates)));
            }
        })
    });
    if hessian {
        group.bench_function("generated/spatial_jacobian_hessian", |b| {
            b.iter(|| {
                for (theta, _) in &inputs {
                    black_box(robot.spatial_jacobian_hessian(black_box(theta)));
                }
            })
        });
    }
    group.bench_function("evaluator/spatial_jacobian_derivative", |b| {
        b.iter(|| {
            for (theta, rates) in &inputs {
                black_box(
                    evaluator.spatial_jacobian_derivative(black_box(theta), black_box(rates)),
                );
            }
        })
    });
    group.finish();
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    let ur5 = Ur5.to_poe_chain().expect("UR5 is a valid chain");
    let panda = Panda.to_poe_chain().expect("Panda is a valid chain");
    bench_robot(&mut criterion, "UR5", &Ur5, &ur5, true);
    bench_robot(&mut criterion, "Panda", &Panda, &panda, false);
    criterion.final_summary();
}
