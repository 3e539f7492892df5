//! The run-time dynamics against the sin/cos floor: the baseline the
//! generated dynamics is measured against (the derive's rows join this
//! group).
//!
//! `cargo bench -p screwgen-robots --bench dynamics` times, for UR5, Panda
//! and iiwa14 with the random inertials of `tests/data/dynamics/` (the
//! Pinocchio comparison's files), on the same 1024 inputs (θ within the
//! joint limits, θ̇ and θ̈ in [−1, 1], gravity [0, 0, −9.81]):
//! - `floor`: N `f64::sin_cos` calls;
//! - `runtime/inverse_dynamics`, `runtime/mass_matrix`,
//!   `runtime/gravity_torques`, `runtime/forward_dynamics`: the
//!   [`Dynamics`] implementation of `PoeChain` (recursive Newton–Euler,
//!   composite rigid bodies, Cholesky);
//! - `dyn_chain/inverse_dynamics`: the same on `DynChain` (heap work
//!   arrays).

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, Throughput};
use screwgen::nalgebra::Vector3;
use screwgen::{Chain, DynChain, Dynamics, Joint, PoeChain};

use screwgen_testkit::Rng;

const BATCH: usize = 1024;

/// The chain of the Pinocchio comparison's `file` (random inertials).
fn load<const N: usize>(file: &str, base: &str, tip: &str) -> (PoeChain<f64, N>, DynChain<f64>) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/dynamics")
        .join(file);
    let chain = DynChain::<f64>::from_urdf_file(path, base, tip).expect("a catalog file");
    let joints: [Joint<f64>; N] = chain.joints().try_into().expect("N joints");
    (PoeChain::new(joints, *chain.home_pose()).unwrap(), chain)
}

/// (θ, θ̇, θ̈): θ within the joint limits, the rates in [−1, 1] (fixed seed).
fn inputs<const N: usize>(chain: &PoeChain<f64, N>) -> Vec<([f64; N], [f64; N], [f64; N])> {
    let mut rng = Rng::new(0x2545_f491_4f6c_dd1d);
    let limits = chain.joint_limits();
    let unit = [Some([-1.0, 1.0]); N];
    (0..BATCH)
        .map(|_| (rng.within(&limits), rng.within(&unit), rng.within(&unit)))
        .collect()
}

fn bench_robot<const N: usize>(
    c: &mut Criterion,
    name: &str,
    (file, base, tip): (&str, &str, &str),
) {
    let (chain, dynamic) = load::<N>(file, base, tip);
    let inputs = inputs(&chain);
    let gravity = Vector3::new(0.0, 0.0, -9.81);
    let mut group = c.benchmark_group(format!("{name} dynamics"));
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("floor", |b| {
        b.iter(|| {
            for (theta, _, _) in &inputs {
                for &angle in black_box(theta) {
                    black_box(angle.sin_cos());
                }
            }
        })
    });
    group.bench_function("runtime/inverse_dynamics", |b| {
        b.iter(|| {
            for (theta, rates, accelerations) in &inputs {
                black_box(chain.inverse_dynamics(black_box(theta), rates, accelerations, &gravity));
            }
        })
    });
    group.bench_function("runtime/mass_matrix", |b| {
        b.iter(|| {
            for (theta, _, _) in &inputs {
                black_box(chain.mass_matrix(black_box(theta)));
            }
        })
    });
    group.bench_function("runtime/gravity_torques", |b| {
        b.iter(|| {
            for (theta, _, _) in &inputs {
                black_box(chain.gravity_torques(black_box(theta), &gravity));
            }
        })
    });
    group.bench_function("runtime/forward_dynamics", |b| {
        b.iter(|| {
            for (theta, rates, torques) in &inputs {
                black_box(
                    chain
                        .forward_dynamics(black_box(theta), rates, torques, &gravity)
                        .ok(),
                );
            }
        })
    });
    group.bench_function("dyn_chain/inverse_dynamics", |b| {
        b.iter(|| {
            for (theta, rates, accelerations) in &inputs {
                black_box(dynamic.inverse_dynamics(
                    black_box(theta),
                    rates,
                    accelerations,
                    &gravity,
                ));
            }
        })
    });
    group.finish();
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    bench_robot::<6>(&mut criterion, "UR5", ("ur5.urdf", "base_link", "tool0"));
    bench_robot::<7>(
        &mut criterion,
        "Panda",
        ("panda.urdf", "panda_link0", "panda_link8"),
    );
    bench_robot::<7>(
        &mut criterion,
        "iiwa14",
        ("iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee"),
    );
    criterion.final_summary();
}
