//! Whole robots: every frame of a tree at once, against the sin/cos floor
//! and the run-time tree evaluator.
//!
//! `cargo bench -p screwgen-robots --bench trees` times, on the same 1024
//! configurations drawn within the joint limits:
//! - G1 (29 joints, five frames): `floor`, 29 `f64::sin_cos` calls; the
//!   generated `frame_poses`, `frame_spatial_jacobians`,
//!   `frame_poses_and_spatial_jacobians` (both in one pass),
//!   `frame_poses + frame_spatial_jacobians` (two calls); the run-time
//!   `PoeTree` computing poses, J^s and J^b;
//! - Panda: all eight link frames' poses (`PandaLinks::frame_poses`) against
//!   the tool pose alone (the serial chain of the same URDF to
//!   `panda_link8`), and the floor of 7 `sin_cos`;
//! - G1, Panda's eight links and Baxter (15 joints, three frames):
//!   `frame_poses_and_spatial_jacobians` as the `Tree` method runs it (its
//!   sines and cosines in AVX2 lanes where the CPU has AVX2 and FMA, see
//!   `screwgen::Tree`, and whole in AVX-512 where the derive chose so), its
//!   scalar path (`scalar path/..`, one `sin_cos` per joint, what every
//!   other CPU and no_std builds run) and its AVX2 path (`AVX2
//!   lanes/..`, what a CPU with AVX2 but not AVX-512 runs), and the same
//!   for `frame_kinematics` (poses, J^s and J^b) but the scalar path,
//!   beside the floor; and `frame_poses_and_spatial_jacobians_into` and
//!   `frame_kinematics_into` into a buffer kept over the calls, as the
//!   method runs them and on the AVX2 path. Results are kept by reference
//!   (`consume`), not copied.
//!
//! Times on a loaded machine are not final: compare instruction counts
//! (`examples/tree_instructions.rs` under callgrind) or op counts (the
//! generated impl's docs).

use std::hint::black_box;

use criterion::{Criterion, Throughput};
use screwgen::__private::one_configuration::{self as oc, Path, TreeBodies};
use screwgen::{Chain, Kinematics, KinematicsBuffer, PoeTree, PosesAndSpatialBuffer, Tree};
use screwgen_robots::{Baxter, PandaLinks, G1};

use screwgen_testkit::Rng;

const BATCH: usize = 1024;

/// The Panda's tool pose alone, from the same URDF.
#[derive(Kinematics)]
#[chain(urdf = "urdf/panda.urdf", base = "panda_link0", tip = "panda_link8")]
struct PandaTool;

fn configurations<const N: usize>(limits: &[Option<[f64; 2]>; N]) -> Vec<[f64; N]> {
    let mut rng = Rng::new(0x2545_f491_4f6c_dd1d);
    (0..BATCH).map(|_| rng.within(limits)).collect()
}

fn floor<const N: usize>(inputs: &[[f64; N]]) {
    for theta in inputs {
        for &angle in black_box(theta) {
            black_box(angle.sin_cos());
        }
    }
}

fn g1(c: &mut Criterion) {
    let inputs = configurations(&Tree::joint_limits(&G1));
    let evaluator: PoeTree<f64, 29, 5> = G1.to_poe_tree().expect("a valid tree");
    let mut group = c.benchmark_group("G1");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("floor", |b| b.iter(|| floor(&inputs)));
    group.bench_function("generated/frame_poses", |b| {
        b.iter(|| {
            for theta in &inputs {
                consume(&G1.frame_poses(black_box(theta)));
            }
        })
    });
    group.bench_function("generated/frame_spatial_jacobians", |b| {
        b.iter(|| {
            for theta in &inputs {
                consume(&G1.frame_spatial_jacobians(black_box(theta)));
            }
        })
    });
    poses_and_spatial(&mut group, &G1, &inputs);
    group.bench_function("generated/frame_poses + frame_spatial_jacobians", |b| {
        b.iter(|| {
            for theta in &inputs {
                consume(&G1.frame_poses(black_box(theta)));
                consume(&G1.frame_spatial_jacobians(black_box(theta)));
            }
        })
    });
    group.bench_function("evaluator/frame_kinematics", |b| {
        b.iter(|| {
            for theta in &inputs {
                consume(&evaluator.frame_kinematics(black_box(theta)));
            }
        })
    });
    group.finish();
}

fn panda(c: &mut Criterion) {
    let inputs = configurations(&Tree::joint_limits(&PandaLinks));
    let mut group = c.benchmark_group("Panda links");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("floor", |b| b.iter(|| floor(&inputs)));
    group.bench_function("generated/tool pose", |b| {
        b.iter(|| {
            for theta in &inputs {
                consume(&PandaTool.forward_kinematics(black_box(theta)));
            }
        })
    });
    group.bench_function("generated/eight link poses", |b| {
        b.iter(|| {
            for theta in &inputs {
                consume(&PandaLinks.frame_poses(black_box(theta)));
            }
        })
    });
    poses_and_spatial(&mut group, &PandaLinks, &inputs);
    group.finish();
}

fn baxter(c: &mut Criterion) {
    let inputs = configurations(&Tree::joint_limits(&Baxter));
    let mut group = c.benchmark_group("Baxter");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("floor", |b| b.iter(|| floor(&inputs)));
    poses_and_spatial(&mut group, &Baxter, &inputs);
    group.finish();
}

/// `frame_poses_and_spatial_jacobians` as the `Tree` method runs it, its
/// scalar path and its AVX2-lanes body (the method's path on a CPU without
/// AVX-512, `Path::Lanes`), and `frame_kinematics` as the method runs it and
/// in AVX2 lanes.
fn poses_and_spatial<T, const N: usize, const F: usize>(
    group: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>,
    tree: &T,
    inputs: &[[f64; N]],
) where
    T: Tree<N, F, Scalar = f64> + TreeBodies<N, F>,
{
    group.bench_function("generated/frame_poses_and_spatial_jacobians", |b| {
        b.iter(|| {
            for theta in inputs {
                consume(&tree.frame_poses_and_spatial_jacobians(black_box(theta)));
            }
        })
    });
    group.bench_function("scalar path/frame_poses_and_spatial_jacobians", |b| {
        b.iter(|| {
            for theta in inputs {
                consume(&oc::frame_poses_and_spatial_jacobians_on(
                    Path::Scalar,
                    tree,
                    black_box(theta),
                ));
            }
        })
    });
    group.bench_function("AVX2 lanes/frame_poses_and_spatial_jacobians", |b| {
        b.iter(|| {
            for theta in inputs {
                let theta = black_box(theta);
                consume(&oc::frame_poses_and_spatial_jacobians_on(
                    Path::Lanes,
                    tree,
                    theta,
                ));
            }
        })
    });
    group.bench_function("generated/frame_kinematics", |b| {
        b.iter(|| {
            for theta in inputs {
                consume(&tree.frame_kinematics(black_box(theta)));
            }
        })
    });
    group.bench_function("AVX2 lanes/frame_kinematics", |b| {
        b.iter(|| {
            for theta in inputs {
                consume(&oc::frame_kinematics_on(
                    Path::Lanes,
                    tree,
                    black_box(theta),
                ));
            }
        })
    });
    // The `_into` forms into a buffer kept over the calls, as a control
    // loop keeps it: only the entries that depend on θ written.
    let mut both = PosesAndSpatialBuffer::<T, N, F>::new();
    let mut all = KinematicsBuffer::<T, N, F>::new();
    for (name, path) in [("generated", None), ("AVX2 lanes", Some(Path::Lanes))] {
        group.bench_function(
            format!("{name}/frame_poses_and_spatial_jacobians_into"),
            |b| {
                b.iter(|| {
                    for theta in inputs {
                        let theta = black_box(theta);
                        match path {
                            None => tree.frame_poses_and_spatial_jacobians_into(theta, &mut both),
                            Some(path) => oc::frame_poses_and_spatial_jacobians_into_on(
                                path, tree, theta, &mut both,
                            ),
                        }
                        consume(&both);
                    }
                })
            },
        );
        group.bench_function(format!("{name}/frame_kinematics_into"), |b| {
            b.iter(|| {
                for theta in inputs {
                    let theta = black_box(theta);
                    match path {
                        None => tree.frame_kinematics_into(theta, &mut all),
                        Some(path) => oc::frame_kinematics_into_on(path, tree, theta, &mut all),
                    }
                    consume(&all);
                }
            })
        });
    }
}

/// Keeps a result alive in memory without copying it (`black_box(value)`
/// would copy the G1's 7 to 14 KB into its argument each call: the
/// harness's time, not the function's).
fn consume<T>(value: &T) {
    black_box(value);
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    g1(&mut criterion);
    panda(&mut criterion);
    baxter(&mut criterion);
    criterion.final_summary();
}
