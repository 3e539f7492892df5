//! Generated kinematics against the run-time evaluator and the sin/cos floor.
//!
//! `cargo bench -p screwgen-robots --bench kinematics` times, for each robot,
//! on the same 1024 configurations drawn within its joint limits:
//! - `floor`: N `f64::sin_cos` calls, the least any implementation must do;
//! - `generated/*`: the derive's `forward_kinematics`, `spatial_jacobian`,
//!   `body_jacobian`, and `kinematics` (all three);
//! - `batch/*`: the batch API at the widest `SimdLevel` this CPU runs (time
//!   per configuration; `benches/batch.rs` times each level);
//! - `evaluator/all`: the run-time `PoeChain` computing all three;
//! - `k/*`: the `k` crate (0.32) on the catalog's URDF of the same robot,
//!   forward kinematics and its (hybrid) Jacobian, checked to agree with ours
//!   before timing; compare with `generated/forward_kinematics + spatial_jacobian`.
//!
//! Each benchmark runs the whole batch per iteration (Criterion warms each up
//! and runs its batches back to back, so the branch predictor of glibc's
//! sin/cos is trained equally for all). After Criterion's own report, a table
//! of medians in ns per call and ratios to the floor is printed.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, Throughput};
use screwgen::nalgebra::SMatrix;
use screwgen::{forward_kinematics_batch, spatial_jacobian_batch, Chain, LaneChain, PoeChain, Se3};
use screwgen_robots::{LbrIiwa14R820, Panda, Ur5};

// `#[path]`: the benches' own helper (reads Criterion's estimates with
// serde_json), shared by four benches of this package only.
#[path = "support/median.rs"]
mod median;
use screwgen_testkit::Rng;

const BATCH: usize = 1024;

/// Configurations uniformly within the joint limits (fixed seed).
fn configurations<const N: usize>(chain: &PoeChain<f64, N>) -> Vec<[f64; N]> {
    let mut rng = Rng::new(0x2545_f491_4f6c_dd1d);
    let limits = chain.joint_limits();
    (0..BATCH).map(|_| rng.within(&limits)).collect()
}

/// A chain that forwards only the three required methods, so that it uses the
/// trait's default `hybrid_jacobian` (from `forward_kinematics` and
/// `spatial_jacobian`): what the generated override is measured against.
struct DefaultsOnly<'a, R>(&'a R);

impl<const N: usize, R: Chain<N, Scalar = f64>> Chain<N> for DefaultsOnly<'_, R> {
    type Scalar = f64;
    fn forward_kinematics(&self, theta: &[f64; N]) -> Se3<f64> {
        self.0.forward_kinematics(theta)
    }
    fn spatial_jacobian(&self, theta: &[f64; N]) -> SMatrix<f64, 6, N> {
        self.0.spatial_jacobian(theta)
    }
    fn body_jacobian(&self, theta: &[f64; N]) -> SMatrix<f64, 6, N> {
        self.0.body_jacobian(theta)
    }
}

/// The `k` crate's serial chain of the same robot, from the catalog's URDF,
/// ending at the flange (`end_joint`, the fixed joint to the tool frame).
fn k_chain(urdf: &str, end_joint: &str) -> k::SerialChain<f64> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("urdf")
        .join(urdf);
    let chain = k::Chain::<f64>::from_urdf_file(&path).expect("the catalog's URDF loads");
    let end = chain.find(end_joint).expect("the flange joint exists");
    k::SerialChain::from_end(end)
}

/// Before timing `k`: its forward kinematics and its Jacobian (the velocity of
/// the flange origin in base axes, [v_p; ω]) agree with ours, J^s's linear
/// rows being v_p − ω × p.
fn check_k_agrees<const N: usize>(
    name: &str,
    robot: &impl Chain<N, Scalar = f64>,
    arm: &k::SerialChain<f64>,
    theta: &[f64; N],
) {
    arm.set_joint_positions_unchecked(theta);
    let end = arm.end_transform();
    let ours = robot.forward_kinematics(theta);
    let k_rotation = end.rotation.to_rotation_matrix();
    for i in 0..3 {
        assert!(
            (end.translation.vector[i] - ours.translation[i]).abs() < 1e-9,
            "{name}: k's FK differs"
        );
        for j in 0..3 {
            assert!(
                (k_rotation[(i, j)] - ours.rotation[(i, j)]).abs() < 1e-9,
                "{name}: k's FK differs"
            );
        }
    }
    let hybrid = k::jacobian(arm);
    let spatial = robot.spatial_jacobian(theta);
    let p = ours.translation;
    for column in 0..N {
        let omega = spatial.fixed_view::<3, 1>(3, column).into_owned();
        let linear = spatial.fixed_view::<3, 1>(0, column) + omega.cross(&p);
        for row in 0..3 {
            assert!(
                (hybrid[(row, column)] - linear[row]).abs() < 1e-9,
                "{name}: k's Jacobian differs"
            );
            assert!(
                (hybrid[(row + 3, column)] - omega[row]).abs() < 1e-9,
                "{name}: k's Jacobian differs"
            );
        }
    }
}

fn bench_robot<const N: usize, R: Chain<N, Scalar = f64> + LaneChain<N>>(
    c: &mut Criterion,
    name: &str,
    robot: &R,
    evaluator: &PoeChain<f64, N>,
    arm: &k::SerialChain<f64>,
) {
    let inputs = configurations(evaluator);
    for theta in inputs.iter().step_by(97) {
        check_k_agrees(name, robot, arm, theta);
    }
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("floor", |b| {
        b.iter(|| {
            for theta in &inputs {
                for &angle in black_box(theta) {
                    black_box(angle.sin_cos());
                }
            }
        })
    });
    group.bench_function("generated/forward_kinematics", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(robot.forward_kinematics(black_box(theta)));
            }
        })
    });
    group.bench_function("generated/spatial_jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(robot.spatial_jacobian(black_box(theta)));
            }
        })
    });
    group.bench_function("generated/body_jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(robot.body_jacobian(black_box(theta)));
            }
        })
    });
    group.bench_function("generated/all", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(robot.kinematics(black_box(theta)));
            }
        })
    });
    let tool_point = screwgen::nalgebra::Vector3::new(0.0, 0.0, 0.1);
    group.bench_function("generated/hybrid_jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(robot.hybrid_jacobian(black_box(theta), &tool_point));
            }
        })
    });
    let defaults = DefaultsOnly(robot);
    group.bench_function("default hybrid_jacobian (from FK + J^s)", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(defaults.hybrid_jacobian(black_box(theta), &tool_point));
            }
        })
    });
    let mut poses = vec![Se3::identity(); BATCH];
    group.bench_function("batch/forward_kinematics", |b| {
        b.iter(|| forward_kinematics_batch(robot, black_box(&inputs), &mut poses))
    });
    let mut jacobians = vec![SMatrix::<f64, 6, N>::zeros(); BATCH];
    group.bench_function("batch/spatial_jacobian", |b| {
        b.iter(|| spatial_jacobian_batch(robot, black_box(&inputs), &mut jacobians))
    });
    group.bench_function("k/forward_kinematics", |b| {
        b.iter(|| {
            for theta in &inputs {
                arm.set_joint_positions_unchecked(black_box(theta));
                black_box(arm.end_transform());
            }
        })
    });
    group.bench_function("k/forward_kinematics + jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                arm.set_joint_positions_unchecked(black_box(theta));
                black_box(arm.end_transform());
                black_box(k::jacobian(arm));
            }
        })
    });
    group.bench_function("generated/forward_kinematics + spatial_jacobian", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(robot.forward_kinematics(black_box(theta)));
                black_box(robot.spatial_jacobian(black_box(theta)));
            }
        })
    });
    group.bench_function("evaluator/all", |b| {
        b.iter(|| {
            for theta in &inputs {
                black_box(evaluator.kinematics(black_box(theta)));
            }
        })
    });
    group.finish();
}

const ROWS: [&str; 13] = [
    "floor",
    "generated/forward_kinematics",
    "generated/spatial_jacobian",
    "generated/body_jacobian",
    "generated/all",
    "generated/forward_kinematics + spatial_jacobian",
    "generated/hybrid_jacobian",
    "default hybrid_jacobian (from FK + J^s)",
    "batch/forward_kinematics",
    "batch/spatial_jacobian",
    "evaluator/all",
    "k/forward_kinematics",
    "k/forward_kinematics + jacobian",
];

/// The median of one benchmark, in ns per call, from Criterion's estimates.
fn median_ns(group: &str, id: &str) -> Option<f64> {
    Some(median::criterion_median_ns(group, id)? / BATCH as f64)
}

fn print_table(robots: &[&str]) {
    println!("\nmedians, ns per call (ratio to the floor of N sin_cos on the same inputs)\n");
    let header: Vec<String> = robots.iter().map(|r| r.to_string()).collect();
    println!("| what | {} |", header.join(" | "));
    println!("|---|{}", "---|".repeat(robots.len()));
    for row in ROWS {
        let cells: Vec<String> = robots
            .iter()
            .map(|robot| {
                let floor = median_ns(robot, "floor");
                match (median_ns(robot, row), floor) {
                    (Some(ns), Some(floor)) => format!("{ns:.1} ({:.2}×)", ns / floor),
                    (Some(ns), None) => format!("{ns:.1}"),
                    _ => "–".to_string(),
                }
            })
            .collect();
        println!("| {row} | {} |", cells.join(" | "));
    }
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    let ur5 = Ur5.to_poe_chain().expect("UR5 is a valid chain");
    let panda = Panda.to_poe_chain().expect("Panda is a valid chain");
    let iiwa = LbrIiwa14R820.to_poe_chain().expect("iiwa is a valid chain");
    let k_ur5 = k_chain("ur5.urdf", "wrist_3_link-tool0_fixed_joint");
    let k_panda = k_chain("panda.urdf", "panda_joint8");
    let k_iiwa = k_chain("iiwa14.urdf", "iiwa_joint_ee");
    bench_robot(&mut criterion, "UR5", &Ur5, &ur5, &k_ur5);
    bench_robot(&mut criterion, "Panda", &Panda, &panda, &k_panda);
    bench_robot(&mut criterion, "iiwa14", &LbrIiwa14R820, &iiwa, &k_iiwa);
    criterion.final_summary();
    print_table(&["UR5", "Panda", "iiwa14"]);
}
