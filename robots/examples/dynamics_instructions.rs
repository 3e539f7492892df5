//! Instruction counts of the generated dynamics, for callgrind (times on a
//! loaded machine mean little; instructions are deterministic):
//!
//! ```sh
//! cargo build --release -p screwgen-robots --features instructions --example dynamics_instructions
//! for robot in ur5 panda iiwa14; do
//!   for what in none floor inverse mass gravity bias forward regressor; do
//!     echo "$robot $what $(valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!       target/release/examples/dynamics_instructions $robot $what 2>&1 | grep Collected)"
//!   done
//! done
//! ```
//!
//! Each run evaluates `what` on the same 1000 states; (its count − the count
//! of `none`) / 1000 is the cost of one call. `print` prints every output on
//! those states, to compare two versions of the generator; `time` prints the
//! least time per call of each function over short runs, and its ratio to
//! the floor's (the least is what an uninterrupted run takes). The chains are the benchmark's
//! (`benches/generated_dynamics.rs`), on the inertials of
//! `tests/data/dynamics/`.

use std::hint::black_box;

use screwgen::nalgebra::Vector3;
use screwgen::{Dynamics, Regressor};

#[derive(screwgen::Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/ur5.urdf",
    base = "base_link",
    tip = "tool0",
    dynamics
)]
struct Ur5;

#[derive(screwgen::Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/panda.urdf",
    base = "panda_link0",
    tip = "panda_link8",
    dynamics
)]
struct Panda;

#[derive(screwgen::Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/iiwa14.urdf",
    base = "iiwa_link_0",
    tip = "iiwa_link_ee",
    dynamics
)]
struct Iiwa14;

mod instructions;
use instructions::{inputs, CALLS};

/// Evaluates the function `what` once at (θ, θ̇, θ̈, g) = (q, v, a, g),
/// `floor` the sin/cos floor and `none` nothing; false for another name.
fn evaluate<const N: usize, const P: usize, R>(
    robot: &R,
    what: &str,
    (q, v, a, g): (&[f64; N], &[f64; N], &[f64; N], &Vector3<f64>),
) -> bool
where
    R: Dynamics<N, Scalar = f64> + Regressor<N, P, Scalar = f64>,
{
    match what {
        "none" => {}
        "floor" => instructions::floor(q),
        "inverse" => drop(black_box(robot.inverse_dynamics(q, v, a, g))),
        "mass" => drop(black_box(robot.mass_matrix(q))),
        "gravity" => drop(black_box(robot.gravity_torques(q, g))),
        "bias" => drop(black_box(robot.bias_torques(q, v, g))),
        "forward" => drop(black_box(robot.forward_dynamics(q, v, a, g))),
        // By reference: moving Y (N × 10 N) into `black_box` would copy it.
        "regressor" => drop(black_box(&robot.joint_torque_regressor(q, v, a, g))),
        _ => return false,
    }
    true
}

/// Every output at (q, v, a, g), one line each, to compare two versions
/// of the generator.
fn print<const N: usize, R: Dynamics<N, Scalar = f64>>(
    robot: &R,
    (q, v, a, g): (&[f64; N], &[f64; N], &[f64; N], &Vector3<f64>),
) {
    let m = robot.mass_matrix(q);
    let outputs = [
        robot.inverse_dynamics(q, v, a, g).as_slice().to_vec(),
        m.as_slice().to_vec(),
        robot.gravity_torques(q, g).as_slice().to_vec(),
        robot.bias_torques(q, v, g).as_slice().to_vec(),
        (robot.forward_dynamics(q, v, a, g)).map_or_else(|_| Vec::new(), |x| x.as_slice().to_vec()),
    ];
    for values in outputs {
        let text: Vec<String> = values.iter().map(|x| format!("{x:e}")).collect();
        println!("{}", text.join(" "));
    }
}

fn run<const N: usize, const P: usize, R>(robot: &R, what: &str)
where
    R: Dynamics<N, Scalar = f64> + Regressor<N, P, Scalar = f64>,
{
    let (theta, rate, acceleration) = (inputs::<N>(0), inputs::<N>(3), inputs::<N>(5));
    let gravity = Vector3::new(0.3, -0.2, -9.8);
    for ((q, v), a) in theta.iter().zip(&rate).zip(&acceleration) {
        let state = (
            black_box(q),
            black_box(v),
            black_box(a),
            black_box(&gravity),
        );
        if what == "print" {
            print(robot, state);
        } else if !evaluate::<N, P, R>(robot, what, state) {
            panic!("unknown function {what}");
        }
    }
}

/// The least time per call of each function over many short runs of 64
/// calls: on a loaded machine the fastest run is the one nobody
/// interrupted, so its time is robust where a median is not.
fn least_times<const N: usize, const P: usize, R>(robot: &R)
where
    R: Dynamics<N, Scalar = f64> + Regressor<N, P, Scalar = f64>,
{
    const RUN: usize = 64;
    let theta = inputs::<N>(0)
        .into_iter()
        .map(|q| q.map(|x| 3.0 * x))
        .collect::<Vec<_>>();
    let (rate, acceleration) = (inputs::<N>(3), inputs::<N>(5));
    let gravity = Vector3::new(0.3, -0.2, -9.8);
    let mut floor = 0.0;
    for what in [
        "floor",
        "inverse",
        "mass",
        "gravity",
        "bias",
        "forward",
        "regressor",
    ] {
        let mut least = f64::INFINITY;
        for trial in 0..20_000 {
            let start = (trial * RUN) % (CALLS - RUN);
            let clock = std::time::Instant::now();
            for call in start..start + RUN {
                let state = (
                    black_box(&theta[call]),
                    black_box(&rate[call]),
                    black_box(&acceleration[call]),
                    black_box(&gravity),
                );
                evaluate::<N, P, R>(robot, what, state);
            }
            least = least.min(clock.elapsed().as_secs_f64() * 1e9 / RUN as f64);
        }
        if what == "floor" {
            floor = least;
        }
        print!("{what} {least:.1} ns ({:.2}x)  ", least / floor);
    }
    println!();
}

fn main() {
    let mut args = std::env::args().skip(1);
    let robot = args.next().unwrap_or_else(|| "ur5".to_string());
    let what = args.next().unwrap_or_else(|| "none".to_string());
    match (robot.as_str(), what.as_str()) {
        ("ur5", "time") => least_times::<6, 60, _>(&Ur5),
        ("panda", "time") => least_times::<7, 70, _>(&Panda),
        ("iiwa14", "time") => least_times::<7, 70, _>(&Iiwa14),
        _ => {}
    }
    if what == "time" {
        return;
    }
    match robot.as_str() {
        "ur5" => run::<6, 60, _>(&Ur5, &what),
        "panda" => run::<7, 70, _>(&Panda, &what),
        "iiwa14" => run::<7, 70, _>(&Iiwa14, &what),
        other => panic!("unknown robot {other}"),
    }
}
