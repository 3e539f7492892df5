//! Generated dynamics against the sin/cos floor.
//!
//! `cargo bench -p screwgen-robots --bench generated_dynamics` times, for UR5, Panda
//! and iiwa14 with the inertials of `tests/data/dynamics/` (the files
//! Pinocchio's answers in `tests/data/pinocchio_dynamics.json` were computed
//! on), on the same 1024 states (θ within the limits, θ̇, θ̈, τ in ±2, a
//! random gravity direction):
//! - `floor`: N `f64::sin_cos` calls, the least any implementation must do;
//! - `generated/*`: the derive's `inverse_dynamics`, `mass_matrix`,
//!   `gravity_torques`, `bias_torques` and `forward_dynamics`.
//!
//! After Criterion's report, a table of medians in ns per call and ratios to
//! the floor is printed. Pinocchio's side, in the same minute:
//! `../shared/anchors/pinocchio` `bench_tree rnea|crba|aba|gravity URDF FRAME`
//! on the same files.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput};
use screwgen::nalgebra::Vector3;
use screwgen::{Dynamics, Kinematics};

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

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/iiwa14.urdf",
    base = "iiwa_link_0",
    tip = "iiwa_link_ee",
    dynamics
)]
struct Iiwa14;

struct State<const N: usize> {
    theta: [f64; N],
    rate: [f64; N],
    acceleration: [f64; N],
    torque: [f64; N],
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
                torque: rng.within(&unbounded),
                gravity: Vector3::from(g).normalize() * 9.81,
            }
        })
        .collect()
}

const FUNCTIONS: [&str; 5] = [
    "inverse_dynamics",
    "mass_matrix",
    "gravity_torques",
    "bias_torques",
    "forward_dynamics",
];

fn bench_robot<const N: usize, R: Dynamics<N, Scalar = f64>>(
    c: &mut Criterion,
    name: &str,
    robot: &R,
) {
    let inputs = states(&robot.joint_limits());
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
    group.bench_function("generated/inverse_dynamics", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                black_box(robot.inverse_dynamics(&s.theta, &s.rate, &s.acceleration, &s.gravity));
            }
        })
    });
    group.bench_function("generated/mass_matrix", |b| {
        b.iter(|| {
            for s in &inputs {
                black_box(robot.mass_matrix(&black_box(s).theta));
            }
        })
    });
    group.bench_function("generated/gravity_torques", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                black_box(robot.gravity_torques(&s.theta, &s.gravity));
            }
        })
    });
    group.bench_function("generated/bias_torques", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                black_box(robot.bias_torques(&s.theta, &s.rate, &s.gravity));
            }
        })
    });
    group.bench_function("generated/forward_dynamics", |b| {
        b.iter(|| {
            for s in &inputs {
                let s = black_box(s);
                black_box(robot.forward_dynamics(&s.theta, &s.rate, &s.torque, &s.gravity)).ok();
            }
        })
    });
    group.finish();
}

fn table() {
    println!("\n| robot | floor (ns) | {} |", FUNCTIONS.join(" | "));
    println!("|---|---|{}", "---|".repeat(FUNCTIONS.len()));
    for robot in ["UR5", "Panda", "iiwa14"] {
        let per_call =
            |id: &str| median::criterion_median_ns(robot, id).map(|ns| ns / BATCH as f64);
        let Some(floor) = per_call("floor") else {
            continue;
        };
        let cells: Vec<String> = FUNCTIONS
            .iter()
            .map(|f| match per_call(&format!("generated/{f}")) {
                Some(ns) => format!("{ns:.1} ns ({:.2}×)", ns / floor),
                None => "–".to_string(),
            })
            .collect();
        println!("| {robot} | {floor:.1} | {} |", cells.join(" | "));
    }
}

fn main() {
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20)
        .configure_from_args();
    bench_robot(&mut c, "UR5", &Ur5);
    bench_robot(&mut c, "Panda", &Panda);
    bench_robot(&mut c, "iiwa14", &Iiwa14);
    c.final_summary();
    table();
}
