//! Joint counts known only at run time: `DynChain` and `DynTree` beside the
//! fixed-size evaluators (`PoeChain`, `PoeTree`) and the generated code.
//!
//! `cargo bench -p screwgen-robots --bench dyn_chain` times, on the same
//! 1024 configurations drawn within the joint limits:
//! - UR5 and Panda: g_e and J^s from the generated code, the `PoeChain`
//!   and the `DynChain` of the same robot;
//! - G1 (29 joints, five frames): every frame's pose from the generated
//!   code, the `PoeTree` and the `DynTree` (allocating, and `_into` the
//!   caller's buffers);
//! - UR5 and Panda: pose IK (`solve_ik` on the `PoeChain`,
//!   `DynChain::solve_ik`; the same solver, the same answers) on 64 of those
//!   configurations' poses, each solved from the next configuration.
//!
//! Times on a loaded machine are not final: compare instruction counts
//! (`examples/evaluator_instructions.rs` under callgrind).

use std::hint::black_box;

use criterion::{Criterion, Throughput};
use screwgen::{solve_ik, Chain, DynChain, DynTree, IkOptions, PoeChain, PoeTree, Tree};
use screwgen_robots::{Panda, Ur5, G1};

use screwgen_testkit::Rng;

const BATCH: usize = 1024;

/// How many of the configurations' poses the IK group solves.
const IK_TARGETS: usize = 64;

fn configurations<const N: usize>(limits: &[Option<[f64; 2]>; N]) -> Vec<[f64; N]> {
    let mut rng = Rng::new(0x2545_f491_4f6c_dd1d);
    (0..BATCH).map(|_| rng.within(limits)).collect()
}

/// g_e and J^s of `generated`, its `PoeChain` and its `DynChain`.
fn chain<C: Chain<N, Scalar = f64>, const N: usize>(
    c: &mut Criterion,
    name: &str,
    generated: &C,
    fixed: PoeChain<f64, N>,
) {
    let inputs = configurations(&generated.joint_limits());
    let dynamic = DynChain::from(fixed);
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("generated/forward_kinematics", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(generated.forward_kinematics(black_box(theta)));
            }
        })
    });
    group.bench_function("PoeChain/forward_kinematics", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(fixed.forward_kinematics(black_box(theta)));
            }
        })
    });
    group.bench_function("DynChain/forward_kinematics", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(dynamic.forward_kinematics(black_box(theta)));
            }
        })
    });
    group.bench_function("generated/spatial_jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(generated.spatial_jacobian(black_box(theta)));
            }
        })
    });
    group.bench_function("PoeChain/spatial_jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(fixed.spatial_jacobian(black_box(theta)));
            }
        })
    });
    group.bench_function("DynChain/spatial_jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(dynamic.spatial_jacobian(black_box(theta)));
            }
        })
    });
    group.finish();

    // Targets and guesses: pose k from configuration k + 1.
    let targets: Vec<_> = inputs[..IK_TARGETS]
        .iter()
        .map(|theta| fixed.forward_kinematics(theta))
        .collect();
    let guesses = &inputs[1..=IK_TARGETS];
    let options = IkOptions::default();
    let mut group = c.benchmark_group(format!("{name}/ik"));
    group.throughput(Throughput::Elements(IK_TARGETS as u64));
    group.bench_function("PoeChain/solve_ik", |b| {
        b.iter(|| {
            for (target, guess) in targets.iter().zip(guesses) {
                black_box(solve_ik(&fixed, black_box(target), guess, &options).ok());
            }
        })
    });
    group.bench_function("DynChain/solve_ik", |b| {
        b.iter(|| {
            for (target, guess) in targets.iter().zip(guesses) {
                black_box(dynamic.solve_ik(black_box(target), guess, &options).ok());
            }
        })
    });
    group.finish();
}

fn g1(c: &mut Criterion) {
    let inputs = configurations(&Tree::joint_limits(&G1));
    let fixed: PoeTree<f64, 29, 5> = G1.to_poe_tree().expect("a valid tree");
    let dynamic = DynTree::from(fixed);
    let mut group = c.benchmark_group("G1");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("generated/frame_poses", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(G1.frame_poses(black_box(theta)));
            }
        })
    });
    group.bench_function("PoeTree/frame_poses", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(fixed.frame_poses(black_box(theta)));
            }
        })
    });
    group.bench_function("DynTree/frame_poses", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(dynamic.frame_poses(black_box(theta)));
            }
        })
    });
    // Into the caller's buffers: nothing allocated per call.
    let mut scratch = dynamic.scratch();
    let mut poses = vec![screwgen::Se3::identity(); 5];
    group.bench_function("DynTree/frame_poses_into", |b| {
        b.iter(|| {
            for theta in &inputs {
                dynamic.frame_poses_into(black_box(theta), &mut scratch, &mut poses);
                black_box(&poses);
            }
        })
    });
    group.finish();
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    chain(
        &mut criterion,
        "UR5",
        &Ur5,
        Ur5.to_poe_chain().expect("a valid chain"),
    );
    chain(
        &mut criterion,
        "Panda",
        &Panda,
        Panda.to_poe_chain().expect("a valid chain"),
    );
    g1(&mut criterion);
    criterion.final_summary();
}
