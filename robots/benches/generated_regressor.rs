//! The generated inertial-parameter regressor against the sin/cos floor and
//! the run-time evaluators.
//!
//! `cargo bench -p screwgen-robots --bench generated_regressor` times, for
//! UR5 and Panda with the inertials of `tests/data/dynamics/`, on the same
//! 1024 states (θ within the limits, θ̇, θ̈ in ±2, a random gravity
//! direction):
//! - `floor`: N `f64::sin_cos` calls, the least any implementation must do;
//! - `generated/joint_torque_regressor`: the derive's Y (N × 10 N);
//! - `generated/inverse_dynamics`: the derive's τ, for scale;
//! - `poe/joint_torque_regressor`: the run-time `PoeChain` (`to_poe_chain()`);
//! - `dyn/joint_torque_regressor`: the run-time `DynChain` (heap-allocated Y).
//!
//! After Criterion's report, a table of medians in ns per call and ratios to
//! the floor is printed. (Pinocchio's `computeJointTorqueRegressor` is not
//! in the anchor tool `../shared/anchors/pinocchio`, so it is not timed.)

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput};
use screwgen::nalgebra::Vector3;
use screwgen::{DynChain, Dynamics, Kinematics, PoeChain, Regressor};

// `#[path]`: the benches' own helper (reads Criterion's estimates with
// serde_json), shared by four benches of this package only.
#[path = "support/median.rs"]
mod median;
use screwgen_testkit::Rng;

const BATCH: usize = 1024;

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/ur5.urdf",
    base = "base_link",
    tip = "tool0",
    dynamics
)]
struct Ur5;

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/panda.urdf",
    base = "panda_link0",
    tip = "panda_link8",
    dynamics
)]
struct Panda;

struct State<const N: usize> {
    theta: [f64; N],
    rate: [f64; N],
    acceleration: [f64; N],
    gravity: Vector3<f64>,
}

fn states<const N: usize>(limits: &[Option<[f64; 2]>; N]) -> Vec<State<N>> {
    let mut rng = Rng::new(0x2545_f491_4f6c_dd1d);
    let unbounded = [Some([-2.0, 2.0]); N];
    (0..BATCH)
        .map(|_| {
            let g = rng.within(&[Some([-1.0, 1.0]); 3]);
            State {
                theta: rng.within(limits),
                rate: rng.within(&unbounded),
                acceleration: rng.within(&unbounded),
                gravity: Vector3::from(g).normalize() * 9.81,
            }
        })
        .collect()
}

const ROWS: [&str; 5] = [
    "generated/joint_torque_regressor",
    "generated/inverse_dynamics",
    "poe/joint_torque_regressor",
    "dyn/joint_torque_regressor",
    "floor",
];

fn bench_robot<R, const N: usize, const P: usize>(
    c: &mut Criterion,
    name: &str,
    robot: &R,
    poe: &PoeChain<f64, N>,
) where
    R: Regressor<N, P, Scalar = f64> + Dynamics<N, Scalar = f64>,
    PoeChain<f64, N>: Regressor<N, P, Scalar = f64>,
{
    let inputs = states(&robot.joint_limits());
    let dynamic = DynChain::from(*poe);
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(BATCH as u64));
    group.bench_function("floor", |b| {
        b.iter(|| {
            for s in &inputs {
                for &angle in black_box(&s.theta) {
                    black_box(angle.sin_cos());
                }
            }
        })
    });
    group.bench_function("generated/joint_torque_regressor", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                // By reference: moving Y into `black_box` copies its
                // N × 10 N entries, a cost of the harness, not of Y.
                let y =
                    robot.joint_torque_regressor(&s.theta, &s.rate, &s.acceleration, &s.gravity);
                black_box(&y);
            }
        })
    });
    group.bench_function("generated/inverse_dynamics", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                black_box(robot.inverse_dynamics(&s.theta, &s.rate, &s.acceleration, &s.gravity));
            }
        })
    });
    group.bench_function("poe/joint_torque_regressor", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                let y: screwgen::nalgebra::SMatrix<f64, N, P> =
                    poe.joint_torque_regressor(&s.theta, &s.rate, &s.acceleration, &s.gravity);
                black_box(&y);
            }
        })
    });
    group.bench_function("dyn/joint_torque_regressor", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                black_box(dynamic.joint_torque_regressor(
                    &s.theta,
                    &s.rate,
                    &s.acceleration,
                    &s.gravity,
                ));
            }
        })
    });
    group.finish();
}

fn table() {
    println!("\n| robot | {} |", ROWS.join(" | "));
    println!("|---|{}", "---|".repeat(ROWS.len()));
    for robot in ["UR5", "Panda"] {
        let group = format!("{robot}_regressor");
        let per_call =
            |id: &str| median::criterion_median_ns(&group, id).map(|ns| ns / BATCH as f64);
        let Some(floor) = per_call("floor") else {
            continue;
        };
        let cells: Vec<String> = ROWS
            .iter()
            .map(|id| match per_call(id) {
                Some(ns) => format!("{ns:.1} ns ({:.2}×)", ns / floor),
                None => "–".to_string(),
            })
            .collect();
        println!("| {robot} | {} |", cells.join(" | "));
    }
}

fn main() {
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20)
        .configure_from_args();
    bench_robot(
        &mut c,
        "UR5_regressor",
        &Ur5,
        &Ur5.to_poe_chain().expect("a valid chain"),
    );
    let panda = Panda.to_poe_chain().expect("a valid chain");
    bench_robot(&mut c, "Panda_regressor", &Panda, &panda);
    c.final_summary();
    table();
}
