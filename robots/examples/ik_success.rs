//! Success rate and time per solve of `screwgen::solve_ik`, against the `k`
//! crate's `JacobianIkSolver`, on the same targets.
//!
//! `cargo run --release -p screwgen-robots --example ik_success [-- COUNT]`
//!
//! For UR5 and Panda: COUNT (default 1000) targets, each the pose of a
//! configuration drawn uniformly within the joint limits (so reachable
//! within them), each solved from another such configuration. A solve
//! counts as a success when it says it converged, the pose it reaches is
//! within 1e-6 m and 1e-6 rad of the target (checked here with the arm's
//! forward kinematics, not the solver's own numbers), the answer is within
//! the joint limits, and it took at most 5 ms. `k` reads the same arm from
//! `robots/urdf/<arm>.urdf`; its forward kinematics is first checked against
//! ours. Prints a Markdown table.

use std::time::{Duration, Instant};

use screwgen::nalgebra as na;
use screwgen::{so3_log, solve_ik, Chain, IkOptions, Se3};
use screwgen_robots::{Panda, Ur5};

use screwgen_testkit::Rng;

const POSITION: f64 = 1e-6;
const ORIENTATION: f64 = 1e-6;
const BUDGET: Duration = Duration::from_millis(5);

/// (position error, orientation error) of `reached` from `target`.
fn pose_error(reached: &Se3<f64>, target: &Se3<f64>) -> (f64, f64) {
    let position = (reached.translation - target.translation).norm();
    let orientation = so3_log(&(reached.rotation.transpose() * target.rotation)).norm();
    (position, orientation)
}

fn within_limits<const N: usize>(theta: &[f64; N], limits: &[Option<[f64; 2]>; N]) -> bool {
    theta.iter().zip(limits).all(|(&value, limit)| match limit {
        Some([low, high]) => *low <= value && value <= *high,
        None => value.is_finite(),
    })
}

/// One solver's results on one arm.
struct Tally {
    solved: usize,
    /// Converged to the tolerances within the limits, however long it took.
    converged: usize,
    total: usize,
    times: Vec<Duration>,
    iterations: usize,
}

impl Tally {
    fn new() -> Self {
        Tally {
            solved: 0,
            converged: 0,
            total: 0,
            times: Vec::new(),
            iterations: 0,
        }
    }

    fn percentile(&self, fraction: f64) -> Duration {
        let mut sorted = self.times.clone();
        sorted.sort();
        let index = ((sorted.len() as f64 - 1.0) * fraction).round() as usize;
        sorted[index]
    }

    fn row(&self, arm: &str, solver: &str, iterations: bool) -> String {
        let iterations = if iterations {
            format!("{:.1}", self.iterations as f64 / self.total as f64)
        } else {
            "–".to_string()
        };
        format!(
            "| {arm} | {solver} | {}/{} ({:.1}%) | {} | {:.1} | {:.1} | {:.1} | {iterations} |",
            self.solved,
            self.total,
            100.0 * self.solved as f64 / self.total as f64,
            self.converged,
            self.percentile(0.5).as_secs_f64() * 1e6,
            self.percentile(0.99).as_secs_f64() * 1e6,
            self.times
                .iter()
                .max()
                .expect("at least one solve")
                .as_secs_f64()
                * 1e6,
        )
    }
}

/// `k`'s view of an arm: its serial chain from the URDF file.
fn k_chain(file: &str, tip_link: &str) -> k::SerialChain<f64> {
    let path = format!("{}/urdf/{file}", env!("CARGO_MANIFEST_DIR"));
    let chain = k::Chain::<f64>::from_urdf_file(&path).expect("the catalog's URDF file reads");
    let tip = chain
        .find_link(tip_link)
        .expect("the URDF file has the tip link");
    k::SerialChain::from_end(tip)
}

fn k_pose(chain: &k::SerialChain<f64>) -> Se3<f64> {
    let isometry = chain.end_transform();
    let m = isometry.to_homogeneous();
    Se3::from_parts(
        na::Matrix3::from_fn(|r, c| m[(r, c)]),
        na::Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]),
    )
}

fn k_isometry(pose: &Se3<f64>) -> k::Isometry3<f64> {
    let h = pose.to_homogeneous();
    let rotation =
        k::nalgebra::Rotation3::from_matrix_unchecked(k::nalgebra::Matrix3::from_fn(|r, c| {
            h[(r, c)]
        }));
    k::Isometry3::from_parts(
        k::Translation3::new(h[(0, 3)], h[(1, 3)], h[(2, 3)]),
        k::UnitQuaternion::from_rotation_matrix(&rotation),
    )
}

fn run<const N: usize, C: Chain<N, Scalar = f64>>(
    name: &str,
    arm: &C,
    k_arm: &k::SerialChain<f64>,
    count: usize,
) -> (Tally, Tally) {
    let limits = arm.joint_limits();
    let mut rng = Rng::new(0x5eed_0000 + N as u64);

    // k's forward kinematics must agree with ours before its IK is timed.
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let theta = rng.within(&limits);
        k_arm
            .set_joint_positions(&theta)
            .expect("within k's limits");
        let (position, orientation) = pose_error(&k_pose(k_arm), &arm.forward_kinematics(&theta));
        worst = worst.max(position).max(orientation);
    }
    assert!(
        worst < 1e-9,
        "{name}: k's forward kinematics differs from ours by {worst:e}"
    );
    eprintln!(
        "{name}: k's forward kinematics agrees with ours to {worst:.1e} over 200 configurations"
    );

    let problems: Vec<([f64; N], [f64; N])> = (0..count)
        .map(|_| (rng.within(&limits), rng.within(&limits)))
        .collect();

    let options = IkOptions::default();
    let mut ours = Tally::new();
    for (truth, start) in &problems {
        let target = arm.forward_kinematics(truth);
        let began = Instant::now();
        let solution = solve_ik(arm, &target, start, &options).expect("valid input");
        let took = began.elapsed();
        let (position, orientation) = pose_error(&arm.forward_kinematics(&solution.theta), &target);
        ours.total += 1;
        ours.times.push(took);
        ours.iterations += solution.iterations;
        if solution.status.is_converged()
            && position <= POSITION
            && orientation <= ORIENTATION
            && within_limits(&solution.theta, &limits)
        {
            ours.converged += 1;
            if took <= BUDGET {
                ours.solved += 1;
            }
        }
    }

    // k: same tolerances, its default step multiplier 0.5; 1000 iterations.
    let solver = k::JacobianIkSolver::new(POSITION, ORIENTATION, 0.5, 1000);
    let mut theirs = Tally::new();
    for (truth, start) in &problems {
        let target = arm.forward_kinematics(truth);
        let k_target = k_isometry(&target);
        k_arm.set_joint_positions(start).expect("within k's limits");
        let began = Instant::now();
        let result = k::InverseKinematicsSolver::solve(&solver, k_arm, &k_target);
        let took = began.elapsed();
        theirs.total += 1;
        theirs.times.push(took);
        let theta: Vec<f64> = k_arm.joint_positions();
        let theta: [f64; N] = core::array::from_fn(|i| theta[i]);
        let (position, orientation) = pose_error(&arm.forward_kinematics(&theta), &target);
        if result.is_ok()
            && position <= POSITION
            && orientation <= ORIENTATION
            && within_limits(&theta, &limits)
        {
            theirs.converged += 1;
            if took <= BUDGET {
                theirs.solved += 1;
            }
        }
    }
    (ours, theirs)
}

fn main() {
    let count = std::env::args()
        .nth(1)
        .map(|arg| arg.parse().expect("COUNT is a number"))
        .unwrap_or(1000);
    let ur5 = run("UR5", &Ur5, &k_chain("ur5.urdf", "tool0"), count);
    let panda = run(
        "Panda",
        &Panda,
        &k_chain("panda.urdf", "panda_link8"),
        count,
    );
    println!(
        "{count} random reachable targets per arm, random starts within the limits; success = \
         converged to {POSITION:e} m and {ORIENTATION:e} rad, within limits, in at most {} ms.\n",
        BUDGET.as_millis()
    );
    println!("| arm | solver | solved (≤ 5 ms) | converged (any time) | median (µs) | 99th percentile (µs) | max (µs) | iterations (mean) |");
    println!("|---|---|---|---|---|---|---|---|");
    for (arm, (ours, theirs)) in [("UR5", &ur5), ("Panda", &panda)] {
        println!(
            "{}",
            ours.row(arm, "screwgen `solve_ik` (LM, restarts)", true)
        );
        // k does not report its iterations.
        println!("{}", theirs.row(arm, "`k` 0.32 `JacobianIkSolver`", false));
    }
}
