//! The batch API at each lane width against the scalar code, per
//! configuration.
//!
//! `cargo bench -p screwgen-robots --bench batch` times, on the same 1024
//! configurations within the joint limits:
//! - UR5 and Panda, g_e and J^s: the generated `Chain` code one configuration
//!   at a time (`scalar`), and `forward_kinematics_batch_with` /
//!   `spatial_jacobian_batch_with` at every `SimdLevel` this CPU runs
//!   (`portable`: `wide`'s f64x4 as compiled, `avx2`, `avx512`);
//! - the Panda read from its URDF at run time (`DynChain::from_urdf_file`,
//!   then a `PoeChain` of seven joints: its lane loops), the same rows;
//! - Panda's seven link frames and flange, as a run-time `PoeTree` and as
//!   the generated `PandaLinks` (`panda_link1` to `panda_link8`):
//!   `Tree::frame_poses` one configuration at a time and `frame_poses_batch_with`
//!   at every level; and the generated `PandaLinks`' every frame J^s
//!   (`J^s`) and every frame pose and J^s at once (`poses+J^s`,
//!   `Batch::frame_poses_and_spatial_jacobians`), the `Tree` methods one
//!   configuration at a time against the batches, and for `PandaLinks` the
//!   same bodies on the scalar path (`scalar-path`: `Path::Scalar`, inlined,
//!   which the methods ran before they ran every body whole in AVX-512 out
//!   of line on CPUs with it);
//! - each of those batches also in structure-of-arrays blocks
//!   (`forward_kinematics_blocks_with` ...: `ThetaBlock`s in, `PoseBlock`s /
//!   `JacobianBlock`s out, no transposes), `blocks-<level>`;
//! - the rayon variants (`_par`) on 65536 configurations against the serial
//!   batch on the same input, in rayon pools of one and of two threads
//!   (`rayon-1`, `rayon-2`), for both layouts.
//!
//! After Criterion's report, tables of medians in ns per configuration and
//! the throughput ratio to `scalar` (to `serial` for the threads) are printed.

use std::hint::black_box;

use criterion::{Criterion, Throughput};
use screwgen::nalgebra::SMatrix;
use screwgen::{
    forward_kinematics_batch, forward_kinematics_batch_par, forward_kinematics_batch_with,
    forward_kinematics_blocks, forward_kinematics_blocks_par, forward_kinematics_blocks_with,
    frame_poses_batch, frame_poses_batch_par, frame_poses_batch_with, frame_poses_blocks,
    frame_poses_blocks_par, frame_poses_blocks_with, spatial_jacobian_batch,
    spatial_jacobian_batch_par, spatial_jacobian_batch_with, spatial_jacobian_blocks,
    spatial_jacobian_blocks_par, spatial_jacobian_blocks_with, Chain, JacobianBlock, LaneChain,
    PoeChain, PoeTree, PoseBlock, Se3, ThetaBlock, Tree,
};
use screwgen_robots::{Panda, Ur5};

// `#[path]`: helpers over screwgen's types shared by one package's test,
// bench and example (targets of one package share no module otherwise);
// the test kit, which the runtime's own tests use, depends on no screwgen.
#[path = "../tests/support/lanes.rs"]
mod lanes;
// `#[path]`: the benches' own helper (reads Criterion's estimates with
// serde_json), shared by four benches of this package only.
#[path = "support/median.rs"]
mod median;

const BATCH: usize = 1024;
const LARGE: usize = 65536;

fn configurations<const N: usize>(limits: &[Option<[f64; 2]>; N], count: usize) -> Vec<[f64; N]> {
    let mut rng = screwgen_testkit::Rng::new(0x2545_f491_4f6c_dd1d);
    (0..count).map(|_| rng.within(limits)).collect()
}

/// The configurations as structure-of-arrays blocks of eight.
fn blocks<const N: usize>(thetas: &[[f64; N]]) -> Vec<ThetaBlock<N>> {
    thetas
        .chunks(8)
        .map(ThetaBlock::from_configurations)
        .collect()
}

/// Rayon pools of one and two threads.
fn pools() -> [(usize, rayon::ThreadPool); 2] {
    [1, 2].map(|threads| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a rayon pool");
        (threads, pool)
    })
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
    let theta_blocks = blocks(&thetas);
    let mut pose_blocks = vec![PoseBlock::default(); theta_blocks.len()];
    let mut jacobian_blocks = vec![JacobianBlock::<N>::ZERO; theta_blocks.len()];
    for level in lanes::levels() {
        group.bench_function(format!("g_e/blocks-{}", level.name()), |b| {
            b.iter(|| {
                forward_kinematics_blocks_with(
                    level,
                    robot,
                    black_box(&theta_blocks),
                    &mut pose_blocks,
                )
            })
        });
        group.bench_function(format!("J^s/blocks-{}", level.name()), |b| {
            b.iter(|| {
                spatial_jacobian_blocks_with(
                    level,
                    robot,
                    black_box(&theta_blocks),
                    &mut jacobian_blocks,
                )
            })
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
    group.bench_function("J^s/serial", |b| {
        b.iter(|| spatial_jacobian_batch(robot, black_box(&thetas), &mut jacobians))
    });
    let theta_blocks = blocks(&thetas);
    let mut pose_blocks = vec![PoseBlock::default(); theta_blocks.len()];
    let mut jacobian_blocks = vec![JacobianBlock::<N>::ZERO; theta_blocks.len()];
    group.bench_function("g_e/blocks-serial", |b| {
        b.iter(|| forward_kinematics_blocks(robot, black_box(&theta_blocks), &mut pose_blocks))
    });
    group.bench_function("J^s/blocks-serial", |b| {
        b.iter(|| spatial_jacobian_blocks(robot, black_box(&theta_blocks), &mut jacobian_blocks))
    });
    for (threads, pool) in pools() {
        group.bench_function(format!("g_e/rayon-{threads}"), |b| {
            b.iter(|| {
                pool.install(|| forward_kinematics_batch_par(robot, black_box(&thetas), &mut poses))
            })
        });
        group.bench_function(format!("J^s/rayon-{threads}"), |b| {
            b.iter(|| {
                pool.install(|| {
                    spatial_jacobian_batch_par(robot, black_box(&thetas), &mut jacobians)
                })
            })
        });
        group.bench_function(format!("g_e/blocks-rayon-{threads}"), |b| {
            b.iter(|| {
                pool.install(|| {
                    forward_kinematics_blocks_par(robot, black_box(&theta_blocks), &mut pose_blocks)
                })
            })
        });
        group.bench_function(format!("J^s/blocks-rayon-{threads}"), |b| {
            b.iter(|| {
                pool.install(|| {
                    spatial_jacobian_blocks_par(
                        robot,
                        black_box(&theta_blocks),
                        &mut jacobian_blocks,
                    )
                })
            })
        });
    }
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
    let theta_blocks = blocks(&thetas);
    let mut pose_blocks = vec![[PoseBlock::default(); 8]; theta_blocks.len()];
    for level in lanes::levels() {
        group.bench_function(format!("frames/blocks-{}", level.name()), |b| {
            b.iter(|| {
                frame_poses_blocks_with(level, tree, black_box(&theta_blocks), &mut pose_blocks)
            })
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
    let theta_blocks = blocks(&thetas);
    let mut pose_blocks = vec![[PoseBlock::default(); 8]; theta_blocks.len()];
    group.bench_function("frames/blocks-serial", |b| {
        b.iter(|| frame_poses_blocks(tree, black_box(&theta_blocks), &mut pose_blocks))
    });
    for (threads, pool) in pools() {
        group.bench_function(format!("frames/rayon-{threads}"), |b| {
            b.iter(|| pool.install(|| frame_poses_batch_par(tree, black_box(&thetas), &mut poses)))
        });
        group.bench_function(format!("frames/blocks-rayon-{threads}"), |b| {
            b.iter(|| {
                pool.install(|| {
                    frame_poses_blocks_par(tree, black_box(&theta_blocks), &mut pose_blocks)
                })
            })
        });
    }
    group.finish();
}

/// The generated `PandaLinks`' every frame J^s (`J^s`) and every frame pose
/// and J^s at once (`poses+J^s`: `Batch::frame_poses_and_spatial_jacobians`,
/// one body), against the `Tree` methods one configuration at a time
/// (`scalar`), at every level and in blocks, in the group of its poses.
fn bench_link_jacobians(c: &mut Criterion) {
    use screwgen::batch::Batch;
    let tree = &screwgen_robots::PandaLinks;
    let thetas = configurations(&tree.joint_limits(), BATCH);
    let theta_blocks = blocks(&thetas);
    let mut group = c.benchmark_group("PandaLinks frames");
    group.throughput(Throughput::Elements(BATCH as u64));
    let mut jacobians = vec![[SMatrix::<f64, 6, 7>::zeros(); 8]; BATCH];
    group.bench_function("J^s/scalar", |b| {
        b.iter(|| {
            for (theta, all) in thetas.iter().zip(&mut jacobians) {
                *all = tree.frame_spatial_jacobians(black_box(theta));
            }
        })
    });
    let mut both = vec![([Se3::identity(); 8], [SMatrix::<f64, 6, 7>::zeros(); 8]); BATCH];
    group.bench_function("poses+J^s/scalar", |b| {
        b.iter(|| {
            for (theta, all) in thetas.iter().zip(&mut both) {
                *all = tree.frame_poses_and_spatial_jacobians(black_box(theta));
            }
        })
    });
    // The same bodies on the scalar path (`Path::Scalar`), inlined here: the
    // methods run them whole in AVX-512 out of line where the CPU has it, and
    // copy the result into the caller's slot.
    {
        use screwgen::__private::one_configuration::{self as oc, Path};
        let mut poses = vec![[Se3::identity(); 8]; BATCH];
        group.bench_function("frames/scalar-path", |b| {
            b.iter(|| {
                for (theta, all) in thetas.iter().zip(&mut poses) {
                    *all = oc::frame_poses_on(Path::Scalar, tree, black_box(theta));
                }
            })
        });
        group.bench_function("J^s/scalar-path", |b| {
            b.iter(|| {
                for (theta, all) in thetas.iter().zip(&mut jacobians) {
                    *all = oc::frame_spatial_jacobians_on(Path::Scalar, tree, black_box(theta));
                }
            })
        });
        group.bench_function("poses+J^s/scalar-path", |b| {
            b.iter(|| {
                for (theta, all) in thetas.iter().zip(&mut both) {
                    *all = oc::frame_poses_and_spatial_jacobians_on(
                        Path::Scalar,
                        tree,
                        black_box(theta),
                    );
                }
            })
        });
    }
    let mut jacobian_blocks = vec![[JacobianBlock::<7>::ZERO; 8]; theta_blocks.len()];
    let mut both_blocks =
        vec![([PoseBlock::default(); 8], [JacobianBlock::<7>::ZERO; 8]); theta_blocks.len()];
    for level in lanes::levels() {
        let batch = Batch::new().level(level);
        group.bench_function(format!("J^s/{}", level.name()), |b| {
            b.iter(|| batch.frame_spatial_jacobians(tree, black_box(&thetas), &mut jacobians))
        });
        group.bench_function(format!("poses+J^s/{}", level.name()), |b| {
            b.iter(|| batch.frame_poses_and_spatial_jacobians(tree, black_box(&thetas), &mut both))
        });
        group.bench_function(format!("J^s/blocks-{}", level.name()), |b| {
            b.iter(|| {
                batch.frame_spatial_jacobians_blocks(
                    tree,
                    black_box(&theta_blocks),
                    &mut jacobian_blocks,
                )
            })
        });
        group.bench_function(format!("poses+J^s/blocks-{}", level.name()), |b| {
            b.iter(|| {
                batch.frame_poses_and_spatial_jacobians_blocks(
                    tree,
                    black_box(&theta_blocks),
                    &mut both_blocks,
                )
            })
        });
    }
    group.finish();
}

/// The median of one benchmark, in ns per configuration.
fn median_ns(group: &str, id: &str, count: usize) -> Option<f64> {
    Some(median::criterion_median_ns(group, id)? / count as f64)
}

fn print_table() {
    const LEVELS: [&str; 8] = [
        "scalar",
        "scalar-path",
        "portable",
        "avx2",
        "avx512",
        "blocks-portable",
        "blocks-avx2",
        "blocks-avx512",
    ];
    println!("\nmedians, ns per configuration (throughput ratio to scalar)\n");
    println!("| what | {} |", LEVELS.join(" | "));
    println!("|---|---|---|---|---|---|---|---|---|");
    for (group, what) in [
        ("UR5", "g_e"),
        ("UR5", "J^s"),
        ("Panda", "g_e"),
        ("Panda", "J^s"),
        ("Panda PoeChain", "g_e"),
        ("Panda PoeChain", "J^s"),
        ("Panda frames", "frames"),
        ("PandaLinks frames", "frames"),
        ("PandaLinks frames", "J^s"),
        ("PandaLinks frames", "poses+J^s"),
    ] {
        let scalar = median_ns(group, &format!("{what}/scalar"), BATCH);
        let cells: Vec<String> = LEVELS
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
    const THREADS: [&str; 6] = [
        "serial",
        "rayon-1",
        "rayon-2",
        "blocks-serial",
        "blocks-rayon-1",
        "blocks-rayon-2",
    ];
    println!("\nthreads, ns per configuration over {LARGE} (ratio to serial)\n");
    println!("| what | {} |", THREADS.join(" | "));
    println!("|---|---|---|---|---|---|---|");
    for (group, what) in [
        ("UR5 threads", "g_e"),
        ("UR5 threads", "J^s"),
        ("Panda threads", "g_e"),
        ("Panda threads", "J^s"),
        ("Panda frames threads", "frames"),
        ("PandaLinks frames threads", "frames"),
    ] {
        let serial = median_ns(group, &format!("{what}/serial"), LARGE);
        let cells: Vec<String> = THREADS
            .iter()
            .map(
                |id| match (median_ns(group, &format!("{what}/{id}"), LARGE), serial) {
                    (Some(ns), Some(serial)) => format!("{ns:.2} ({:.2}×)", serial / ns),
                    _ => "–".to_string(),
                },
            )
            .collect();
        println!("| {group} {what} | {} |", cells.join(" | "));
    }
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    let tree: PoeTree<f64, 7, 8> =
        lanes::link_frames(&Panda.to_poe_chain().expect("Panda is a valid chain"));
    bench_chain(&mut criterion, "UR5", &Ur5);
    bench_chain(&mut criterion, "Panda", &Panda);
    // The Panda read from its URDF at run time, as a `PoeChain` (its lane
    // loops): the batch of a chain known only at run time.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/panda.urdf");
    let read = screwgen::DynChain::from_urdf_file(path, "panda_link0", "panda_link8")
        .expect("the catalog's Panda");
    let poe = PoeChain::<f64, 7>::try_from(&read).expect("seven joints");
    bench_chain(&mut criterion, "Panda PoeChain", &poe);
    bench_frames(&mut criterion, "Panda frames", &tree);
    bench_frames(
        &mut criterion,
        "PandaLinks frames",
        &screwgen_robots::PandaLinks,
    );
    bench_link_jacobians(&mut criterion);
    criterion.final_summary();
    print_table();
}
