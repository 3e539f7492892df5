//! The batch API at each lane width against the scalar code, per
//! configuration.
//!
//! `cargo bench -p screwgen-robots --bench batch` times, on the same 1024
//! configurations within the joint limits:
//! - UR5 and Panda, g_e and J^s: the generated `Chain` code one configuration
//!   at a time (`scalar`), and `forward_kinematics_batch_with` /
//!   `spatial_jacobian_batch_with` at every `SimdLevel` this CPU runs
//!   (`portable`: `wide`'s f64x4 as compiled, `avx2`, `avx512`);
//! - Panda's seven link frames and flange, as a run-time `PoeTree` and as
//!   the generated `PandaLinks` (`panda_link1` to `panda_link8`):
//!   `Tree::frame_poses` one configuration at a time and `frame_poses_batch_with`
//!   at every level;
//! - the rayon variants (`_par`) on 65536 configurations against the serial
//!   batch on the same input: run with `RAYON_NUM_THREADS=1` and `=2` to see
//!   the scaling over the cores.
//!
//! After Criterion's report, a table of medians in ns per configuration and
//! the throughput ratio to `scalar` is printed.

use std::hint::black_box;

use criterion::{Criterion, Throughput};
use screwgen::nalgebra::SMatrix;
use screwgen::{
    forward_kinematics_batch, forward_kinematics_batch_par, forward_kinematics_batch_with,
    frame_poses_batch, frame_poses_batch_par, frame_poses_batch_with, spatial_jacobian_batch,
    spatial_jacobian_batch_par, spatial_jacobian_batch_with, Chain, LaneChain, PoeTree, Se3, Tree,
};
use screwgen_robots::{Panda, Ur5};

#[path = "../tests/support/lanes.rs"]
mod lanes;
#[path = "support/median.rs"]
mod median;
#[path = "../tests/support/mod.rs"]
mod support;

const BATCH: usize = 1024;
const LARGE: usize = 65536;

fn configurations<const N: usize>(limits: &[Option<[f64; 2]>; N], count: usize) -> Vec<[f64; N]> {
    let mut rng = support::Sampler::new(0x2545_f491_4f6c_dd1d);
    (0..count).map(|_| rng.within(limits)).collect()
}

fn bench_chain<const N: usize>(
    c: &mut Criterion,
    name: &str,
    robot: &(impl Chain<N, Scalar = f64> + LaneChain<N> + Sync),
) {
    let thetas = configurations(&robot.joint_limits(), BATCH);
    let mut poses = vec![Se3::identity(); BATCH];
    let mut jacobians = vec![SMatrix::<f64, 6, N>::zeros(); BATCH];
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("g_e/scalar", |b| {
        b.iter(|| {
            for (theta, pose) in thetas.iter().zip(&mut poses) {
                *pose = robot.forward_kinematics(black_box(theta));
            }
        })
    });
    group.bench_function("J^s/scalar", |b| {
        b.iter(|| {
            for (theta, jacobian) in thetas.iter().zip(&mut jacobians) {
                *jacobian = robot.spatial_jacobian(black_box(theta));
            }
        })
    });
    for level in lanes::levels() {
        group.bench_function(format!("g_e/{}", level.name()), |b| {
            b.iter(|| forward_kinematics_batch_with(level, robot, black_box(&thetas), &mut poses))
        });
        group.bench_function(format!("J^s/{}", level.name()), |b| {
            b.iter(|| spatial_jacobian_batch_with(level, robot, black_box(&thetas), &mut jacobians))
        });
    }
    group.finish();

    let thetas = configurations(&robot.joint_limits(), LARGE);
    let mut poses = vec![Se3::identity(); LARGE];
    let mut jacobians = vec![SMatrix::<f64, 6, N>::zeros(); LARGE];
    let mut group = c.benchmark_group(format!("{name} threads"));
    group.throughput(Throughput::Elements(LARGE as u64));
    group.bench_function("g_e/serial", |b| {
        b.iter(|| forward_kinematics_batch(robot, black_box(&thetas), &mut poses))
    });
    group.bench_function("g_e/rayon", |b| {
        b.iter(|| forward_kinematics_batch_par(robot, black_box(&thetas), &mut poses))
    });
    group.bench_function("J^s/serial", |b| {
        b.iter(|| spatial_jacobian_batch(robot, black_box(&thetas), &mut jacobians))
    });
    group.bench_function("J^s/rayon", |b| {
        b.iter(|| spatial_jacobian_batch_par(robot, black_box(&thetas), &mut jacobians))
    });
    group.finish();
}

fn bench_frames<R>(c: &mut Criterion, name: &str, tree: &R)
where
    R: screwgen::LaneTree<7, 8> + Tree<7, 8, Scalar = f64> + Sync,
{
    let thetas = configurations(&tree.joint_limits(), BATCH);
    let mut poses = vec![[Se3::identity(); 8]; BATCH];
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("frames/scalar", |b| {
        b.iter(|| {
            for (theta, all) in thetas.iter().zip(&mut poses) {
                *all = tree.frame_poses(black_box(theta));
            }
        })
    });
    for level in lanes::levels() {
        group.bench_function(format!("frames/{}", level.name()), |b| {
            b.iter(|| frame_poses_batch_with(level, tree, black_box(&thetas), &mut poses))
        });
    }
    group.finish();

    let thetas = configurations(&tree.joint_limits(), LARGE);
    let mut poses = vec![[Se3::identity(); 8]; LARGE];
    let mut group = c.benchmark_group(format!("{name} threads"));
    group.throughput(Throughput::Elements(LARGE as u64));
    group.bench_function("frames/serial", |b| {
        b.iter(|| frame_poses_batch(tree, black_box(&thetas), &mut poses))
    });
    group.bench_function("frames/rayon", |b| {
        b.iter(|| frame_poses_batch_par(tree, black_box(&thetas), &mut poses))
    });
    group.finish();
}

/// The median of one benchmark, in ns per configuration.
fn median_ns(group: &str, id: &str, count: usize) -> Option<f64> {
    Some(median::criterion_median_ns(group, id)? / count as f64)
}

fn print_table() {
    println!("\nmedians, ns per configuration (throughput ratio to scalar)\n");
    println!("| what | scalar | portable | avx2 | avx512 |");
    println!("|---|---|---|---|---|");
    for (group, what) in [
        ("UR5", "g_e"),
        ("UR5", "J^s"),
        ("Panda", "g_e"),
        ("Panda", "J^s"),
        ("Panda frames", "frames"),
        ("PandaLinks frames", "frames"),
    ] {
        let scalar = median_ns(group, &format!("{what}/scalar"), BATCH);
        let cells: Vec<String> = ["scalar", "portable", "avx2", "avx512"]
            .iter()
            .map(
                |level| match (median_ns(group, &format!("{what}/{level}"), BATCH), scalar) {
                    (Some(ns), Some(scalar)) => format!("{ns:.1} ({:.2}×)", scalar / ns),
                    _ => "–".to_string(),
                },
            )
            .collect();
        println!("| {group} {what} | {} |", cells.join(" | "));
    }
    let threads = std::env::var("RAYON_NUM_THREADS").unwrap_or_else(|_| "all".into());
    println!("\nthreads ({threads}), ns per configuration over {LARGE}\n");
    println!("| what | serial | rayon |");
    println!("|---|---|---|");
    for (group, what) in [
        ("UR5 threads", "g_e"),
        ("UR5 threads", "J^s"),
        ("Panda threads", "g_e"),
        ("Panda threads", "J^s"),
        ("Panda frames threads", "frames"),
        ("PandaLinks frames threads", "frames"),
    ] {
        let cell = |id: &str| {
            median_ns(group, &format!("{what}/{id}"), LARGE)
                .map_or("–".to_string(), |ns| format!("{ns:.2}"))
        };
        println!(
            "| {group} {what} | {} | {} |",
            cell("serial"),
            cell("rayon")
        );
    }
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    let tree: PoeTree<f64, 7, 8> =
        lanes::link_frames(&Panda.to_poe_chain().expect("Panda is a valid chain"));
    bench_chain(&mut criterion, "UR5", &Ur5);
    bench_chain(&mut criterion, "Panda", &Panda);
    bench_frames(&mut criterion, "Panda frames", &tree);
    bench_frames(
        &mut criterion,
        "PandaLinks frames",
        &screwgen_robots::PandaLinks,
    );
    criterion.final_summary();
    print_table();
}
