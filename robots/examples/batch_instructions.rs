//! One workload of the batch benchmarks, run once over 1024 configurations,
//! for instruction counts with callgrind (deterministic, unlike times on a
//! shared machine):
//!
//! ```text
//! cargo build --release -p screwgen-robots --features instructions --example batch_instructions
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     --toggle-collect='batch_instructions::measured' \
//!     target/release/examples/batch_instructions ur5-fk avx2
//! ```
//!
//! Workloads: `ur5-fk`, `ur5-js`, `panda-fk`, `panda-js`, `panda-frames`
//! (Panda's link frames as a run-time `PoeTree`), `panda-links` (the
//! generated `PandaLinks`), `panda-links-js` (its frames' J^s), `panda-links-both` (poses and J^s
//! at once); levels: `scalar` (the generated `Chain` code, or
//! `Tree::frame_poses` for the frames, one configuration at a time),
//! `portable`, `avx2`,
//! `avx512` (valgrind does not run AVX-512, so under it `avx512` is refused),
//! and the same levels in structure-of-arrays blocks (`blocks-portable`,
//! `blocks-avx2`, `blocks-avx512`: `forward_kinematics_blocks_with` ...).
//! "Ir" in callgrind's summary divided by 1024 is instructions per
//! configuration.
//!
//! `batch_instructions times` instead prints least times of the generated
//! `PandaLinks`' batches (every frame's pose, every frame's J^s, and both at
//! once from one body: `Batch::frame_poses_and_spatial_jacobians`) at every
//! level this CPU runs, both layouts, against the scalar `Tree` methods on
//! the same 1024 configurations: ns per configuration, the least of 15
//! batches in each of 5 rounds, the levels taking turns within a round (so
//! that the machine's load falls on all of them alike):
//!
//! ```text
//! cargo run --release -p screwgen-robots --features instructions --example batch_instructions -- times
//! ```
//!
//! (`times 64` for batches of 64 configurations, whose outputs stay in the
//! first-level cache.) Two more rows stand next to the method: `scalar-path`,
//! the same body on the scalar path (`Path::Scalar`: sines and cosines one at
//! a time, the body compiled as the caller is), which the method ran before
//! it ran every body whole in AVX-512 on CPUs that have it; and
//! `stores-only`, a copy of one output into every configuration's (no
//! kinematics): what writing the outputs alone costs, the floor under any
//! batch in this layout.

use std::hint::black_box;

use screwgen::batch::Batch;
use screwgen::nalgebra::SMatrix;
use screwgen::{
    forward_kinematics_batch_with, forward_kinematics_blocks_with, frame_poses_batch_with,
    frame_poses_blocks_with, frame_spatial_jacobians_batch_with,
    frame_spatial_jacobians_blocks_with, spatial_jacobian_batch_with, spatial_jacobian_blocks_with,
    Chain, JacobianBlock, LaneChain, LaneTree, PoeTree, PoseBlock, Se3, SimdLevel, ThetaBlock,
    Tree,
};
use screwgen_robots::{Panda, PandaLinks, Ur5};

// `#[path]`: helpers over screwgen's types shared by one package's test,
// bench and example (targets of one package share no module otherwise);
// the test kit, which the runtime's own tests use, depends on no screwgen.
#[path = "../tests/support/lanes.rs"]
mod lanes;

/// Configurations per batch: 1024, or the `times` mode's second argument.
static BATCH: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(1024);

/// The batch length.
fn batch() -> usize {
    BATCH.load(std::sync::atomic::Ordering::Relaxed)
}

fn configurations<const N: usize>(limits: &[Option<[f64; 2]>; N]) -> Vec<[f64; N]> {
    let mut rng = screwgen_testkit::Rng::new(0x2545_f491_4f6c_dd1d);
    (0..batch()).map(|_| rng.within(limits)).collect()
}

/// The workload whose instructions are counted.
#[inline(never)]
fn measured(run: &mut dyn FnMut()) {
    run();
}

/// The configurations as structure-of-arrays blocks of eight.
fn blocks<const N: usize>(thetas: &[[f64; N]]) -> Vec<ThetaBlock<N>> {
    thetas
        .chunks(8)
        .map(ThetaBlock::from_configurations)
        .collect()
}

fn chain<'a, const N: usize>(
    robot: &'a (impl Chain<N, Scalar = f64> + LaneChain<N>),
    what: &str,
    level: Option<SimdLevel>,
    in_blocks: bool,
) -> Box<dyn FnMut() + 'a> {
    let thetas = configurations(&robot.joint_limits());
    if let (true, Some(level)) = (in_blocks, level) {
        let thetas = blocks(&thetas);
        let mut poses = vec![PoseBlock::default(); thetas.len()];
        let mut jacobians = vec![JacobianBlock::<N>::ZERO; thetas.len()];
        return match what {
            "fk" => Box::new(move || {
                forward_kinematics_blocks_with(level, robot, black_box(&thetas), &mut poses)
                    .unwrap();
                black_box(&poses);
            }),
            _ => Box::new(move || {
                spatial_jacobian_blocks_with(level, robot, black_box(&thetas), &mut jacobians)
                    .unwrap();
                black_box(&jacobians);
            }),
        };
    }
    let mut poses = vec![Se3::identity(); batch()];
    let mut jacobians = vec![SMatrix::<f64, 6, N>::zeros(); batch()];
    match (what, level) {
        ("fk", None) => Box::new(move || {
            for (theta, pose) in thetas.iter().zip(&mut poses) {
                *pose = robot.forward_kinematics(black_box(theta));
            }
            black_box(&poses);
        }),
        ("js", None) => Box::new(move || {
            for (theta, jacobian) in thetas.iter().zip(&mut jacobians) {
                *jacobian = robot.spatial_jacobian(black_box(theta));
            }
            black_box(&jacobians);
        }),
        ("fk", Some(level)) => Box::new(move || {
            forward_kinematics_batch_with(level, robot, black_box(&thetas), &mut poses).unwrap();
            black_box(&poses);
        }),
        ("js", Some(level)) => Box::new(move || {
            spatial_jacobian_batch_with(level, robot, black_box(&thetas), &mut jacobians).unwrap();
            black_box(&jacobians);
        }),
        _ => panic!("unknown workload {what}"),
    }
}

fn frames<R>(tree: &R, level: Option<SimdLevel>, in_blocks: bool) -> Box<dyn FnMut() + '_>
where
    R: LaneTree<7, 8> + Tree<7, 8, Scalar = f64>,
{
    let thetas = configurations(&tree.joint_limits());
    if let (true, Some(level)) = (in_blocks, level) {
        let thetas = blocks(&thetas);
        let mut poses = vec![[PoseBlock::default(); 8]; thetas.len()];
        return Box::new(move || {
            frame_poses_blocks_with(level, tree, black_box(&thetas), &mut poses).unwrap();
            black_box(&poses);
        });
    }
    let mut poses = vec![[Se3::identity(); 8]; batch()];
    match level {
        None => Box::new(move || {
            for (theta, all) in thetas.iter().zip(&mut poses) {
                *all = tree.frame_poses(black_box(theta));
            }
            black_box(&poses);
        }),
        Some(level) => Box::new(move || {
            frame_poses_batch_with(level, tree, black_box(&thetas), &mut poses).unwrap();
            black_box(&poses);
        }),
    }
}

/// The least ns per configuration of `run` over 15 batches of `count`
/// configurations, after a warm-up of 50 ms.
fn least(count: usize, run: &mut dyn FnMut()) -> f64 {
    let start = std::time::Instant::now();
    while start.elapsed().as_secs_f64() < 0.05 {
        run();
    }
    (0..15)
        .map(|_| {
            let start = std::time::Instant::now();
            run();
            start.elapsed().as_secs_f64() * 1e9 / count as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// Every frame's J^s of the generated `PandaLinks`, one workload as in
/// [`frames`].
fn frame_jacobians(level: Option<SimdLevel>, in_blocks: bool) -> Box<dyn FnMut()> {
    let tree = &PandaLinks;
    let thetas = configurations(&tree.joint_limits());
    if let (true, Some(level)) = (in_blocks, level) {
        let thetas = blocks(&thetas);
        let mut jacobians = vec![[JacobianBlock::<7>::ZERO; 8]; thetas.len()];
        return Box::new(move || {
            frame_spatial_jacobians_blocks_with(level, tree, black_box(&thetas), &mut jacobians)
                .unwrap();
            black_box(&jacobians);
        });
    }
    let mut jacobians = vec![[SMatrix::<f64, 6, 7>::zeros(); 8]; batch()];
    match level {
        None => Box::new(move || {
            for (theta, all) in thetas.iter().zip(&mut jacobians) {
                *all = tree.frame_spatial_jacobians(black_box(theta));
            }
            black_box(&jacobians);
        }),
        Some(level) => Box::new(move || {
            frame_spatial_jacobians_batch_with(level, tree, black_box(&thetas), &mut jacobians)
                .unwrap();
            black_box(&jacobians);
        }),
    }
}

/// Every frame's pose and J^s of the generated `PandaLinks` at once (the
/// fused batch, `Tree::frame_poses_and_spatial_jacobians` one configuration
/// at a time for `None`), one workload as in [`frames`].
fn frame_poses_and_jacobians(level: Option<SimdLevel>, in_blocks: bool) -> Box<dyn FnMut()> {
    let tree = &PandaLinks;
    let thetas = configurations(&tree.joint_limits());
    if let (true, Some(level)) = (in_blocks, level) {
        let thetas = blocks(&thetas);
        let mut outputs =
            vec![([PoseBlock::default(); 8], [JacobianBlock::<7>::ZERO; 8]); thetas.len()];
        let batch = Batch::new().level(level);
        return Box::new(move || {
            batch
                .frame_poses_and_spatial_jacobians_blocks(tree, black_box(&thetas), &mut outputs)
                .unwrap();
            black_box(&outputs);
        });
    }
    let mut outputs = vec![([Se3::identity(); 8], [SMatrix::<f64, 6, 7>::zeros(); 8]); batch()];
    match level {
        None => Box::new(move || {
            for (theta, all) in thetas.iter().zip(&mut outputs) {
                *all = tree.frame_poses_and_spatial_jacobians(black_box(theta));
            }
            black_box(&outputs);
        }),
        Some(level) => {
            let batch = Batch::new().level(level);
            Box::new(move || {
                batch
                    .frame_poses_and_spatial_jacobians(tree, black_box(&thetas), &mut outputs)
                    .unwrap();
                black_box(&outputs);
            })
        }
    }
}

/// `PandaLinks`' body `what` ("poses", "J^s", "poses and J^s") on the
/// scalar path one configuration at a time (`scalar-path` in [`times`]).
fn scalar_path(what: &str) -> Box<dyn FnMut()> {
    use screwgen::__private::one_configuration::{self as oc, Path};
    let tree = &PandaLinks;
    let thetas = configurations(&tree.joint_limits());
    let mut poses = vec![[Se3::identity(); 8]; batch()];
    let mut jacobians = vec![[SMatrix::<f64, 6, 7>::zeros(); 8]; batch()];
    let mut both = vec![([Se3::identity(); 8], [SMatrix::<f64, 6, 7>::zeros(); 8]); batch()];
    match what {
        "poses" => Box::new(move || {
            for (theta, all) in thetas.iter().zip(&mut poses) {
                *all = oc::frame_poses_on(Path::Scalar, tree, black_box(theta));
            }
            black_box(&poses);
        }),
        "J^s" => Box::new(move || {
            for (theta, all) in thetas.iter().zip(&mut jacobians) {
                *all = oc::frame_spatial_jacobians_on(Path::Scalar, tree, black_box(theta));
            }
            black_box(&jacobians);
        }),
        _ => Box::new(move || {
            for (theta, all) in thetas.iter().zip(&mut both) {
                *all =
                    oc::frame_poses_and_spatial_jacobians_on(Path::Scalar, tree, black_box(theta));
            }
            black_box(&both);
        }),
    }
}

/// One output copied into every configuration's, in the layout of the
/// `Batch` methods (`stores-only` in [`times`]): what writing `what`'s
/// outputs alone costs.
fn stores_only(what: &str) -> Box<dyn FnMut()> {
    fn copies<O: Copy + 'static>(output: O) -> Box<dyn FnMut()> {
        let mut outputs = vec![output; batch()];
        Box::new(move || {
            let output = black_box(output);
            for slot in outputs.iter_mut() {
                *slot = output;
            }
            black_box(&outputs);
        })
    }
    let tree = &PandaLinks;
    let theta = [0.1; 7];
    match what {
        "poses" => copies(tree.frame_poses(&theta)),
        "J^s" => copies(tree.frame_spatial_jacobians(&theta)),
        _ => copies(tree.frame_poses_and_spatial_jacobians(&theta)),
    }
}

/// The `times` mode: least times of `PandaLinks`' batches, see the module
/// docs.
fn times() {
    let levels: Vec<(String, Option<SimdLevel>, bool)> =
        std::iter::once(("method".into(), None, false))
            .chain(lanes::levels().into_iter().flat_map(|level| {
                [
                    (level.name().to_string(), Some(level), false),
                    (format!("blocks-{}", level.name()), Some(level), true),
                ]
            }))
            .collect();
    for (what, workload) in [
        (
            "poses",
            &(|level, in_blocks| frames(&PandaLinks, level, in_blocks))
                as &dyn Fn(Option<SimdLevel>, bool) -> Box<dyn FnMut()>,
        ),
        ("J^s", &frame_jacobians),
        ("poses and J^s", &frame_poses_and_jacobians),
    ] {
        let mut runs: Vec<Box<dyn FnMut()>> = levels
            .iter()
            .map(|(_, level, in_blocks)| workload(*level, *in_blocks))
            .collect();
        runs.insert(1, scalar_path(what));
        runs.insert(2, stores_only(what));
        let mut levels = levels.clone();
        levels.insert(1, ("scalar-path".into(), None, false));
        levels.insert(2, ("stores-only".into(), None, false));
        let mut best = vec![f64::INFINITY; runs.len()];
        for _ in 0..5 {
            for (run, best) in runs.iter_mut().zip(&mut best) {
                *best = best.min(least(batch(), &mut **run));
            }
        }
        let cells: Vec<String> = levels
            .iter()
            .zip(&best)
            .map(|((name, _, _), ns)| format!("{name} {ns:.1} ns ({:.2}x)", best[0] / ns))
            .collect();
        println!("PandaLinks {what}: {}", cells.join("; "));
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("times") {
        if let Some(count) = args.get(2) {
            let count = count.parse().expect("a batch length");
            BATCH.store(count, std::sync::atomic::Ordering::Relaxed);
        }
        times();
        return;
    }
    let (workload, level) = match args.as_slice() {
        [_, workload, level] => (workload.as_str(), level.as_str()),
        _ => panic!("usage: batch_instructions <ur5-fk|ur5-js|panda-fk|panda-js|panda-frames|panda-links|panda-links-js|panda-links-both> <scalar|[blocks-]portable|[blocks-]avx2|[blocks-]avx512>"),
    };
    let (in_blocks, level) = match level.strip_prefix("blocks-") {
        Some(level) => (true, level),
        None => (false, level),
    };
    let level = match level {
        "scalar" => None,
        "portable" => Some(SimdLevel::PORTABLE),
        "avx2" => Some(SimdLevel::avx2().expect("this CPU has no AVX2 and FMA")),
        "avx512" => Some(SimdLevel::avx512().expect("this CPU (or valgrind) has no AVX-512F")),
        other => panic!("unknown level {other}"),
    };
    let tree: PoeTree<f64, 7, 8> = lanes::link_frames(&Panda.to_poe_chain().unwrap());
    let mut run = match workload {
        "ur5-fk" => chain(&Ur5, "fk", level, in_blocks),
        "ur5-js" => chain(&Ur5, "js", level, in_blocks),
        "panda-fk" => chain(&Panda, "fk", level, in_blocks),
        "panda-js" => chain(&Panda, "js", level, in_blocks),
        "panda-frames" => frames(&tree, level, in_blocks),
        "panda-links" => frames(&PandaLinks, level, in_blocks),
        "panda-links-js" => frame_jacobians(level, in_blocks),
        "panda-links-both" => frame_poses_and_jacobians(level, in_blocks),
        other => panic!("unknown workload {other}"),
    };
    // Once to warm up (the cached CPU check, first-touch of the outputs).
    run();
    measured(&mut *run);
}
