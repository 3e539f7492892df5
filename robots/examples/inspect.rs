//! Pose, J^s and J^b of a catalog arm at a configuration, the check
//! J^s = Ad_{g_e} J^b, and the speed of the generated code against the
//! run-time evaluator, timed on the benchmark's inputs (1024 configurations
//! uniform within the joint limits, the same seed as `benches/kinematics.rs`):
//! the time of one fixed θ depends on how its angles fall in sin/cos's
//! ranges and on a branch predictor trained by repeating it, so it is not
//! what the benchmark reports.
//!
//! ```text
//! cargo run --release -p screwgen-robots --example inspect -- ur5 0.1 -0.5 0.9 0.2 1.1 -0.3
//! ```
//! The first argument names the arm (planar, stanford, ur5, ur10, panda, iiwa,
//! cobra); the joint values (radians, metres for prismatic joints) default to
//! a fixed configuration.

use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

use screwgen::{Chain, PoeChain};
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, PlanarRR, StanfordArm, Ur10, Ur5};

#[path = "../tests/support/mod.rs"]
mod support;
use support::Sampler;

/// The benchmark's batch: its size and seed (`benches/kinematics.rs`).
const BATCH: usize = 1024;
const BENCH_SEED: u64 = 0x2545_f491_4f6c_dd1d;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map(String::as_str).unwrap_or("ur5");
    let values: Result<Vec<f64>, _> = args.iter().skip(1).map(|a| a.parse::<f64>()).collect();
    let Ok(values) = values else {
        eprintln!("joint values must be numbers, found {:?}", &args[1..]);
        return ExitCode::FAILURE;
    };
    let result = match name {
        "planar" => {
            let arm = PlanarRR { l1: 0.7, l2: 0.45 };
            inspect(
                "planar RR example (l1 = 0.7, l2 = 0.45)",
                &arm,
                arm.to_poe_chain(),
                &values,
            )
        }
        "stanford" => {
            let arm = StanfordArm { l0: 0.5, l1: 0.3 };
            inspect(
                "Stanford arm example, RRPRRR (l0 = 0.5, l1 = 0.3)",
                &arm,
                arm.to_poe_chain(),
                &values,
            )
        }
        "ur5" => inspect("Universal Robots UR5", &Ur5, Ur5.to_poe_chain(), &values),
        "ur10" => inspect("Universal Robots UR10", &Ur10, Ur10.to_poe_chain(), &values),
        "panda" => inspect("Franka Emika Panda", &Panda, Panda.to_poe_chain(), &values),
        "iiwa" => inspect(
            "KUKA LBR iiwa 14 R820",
            &LbrIiwa14R820,
            LbrIiwa14R820.to_poe_chain(),
            &values,
        ),
        "cobra" => inspect(
            "Omron Adept Cobra s600",
            &CobraS600,
            CobraS600.to_poe_chain(),
            &values,
        ),
        other => Err(format!(
            "unknown arm `{other}`; expected planar, stanford, ur5, ur10, panda, iiwa or cobra"
        )),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}

fn inspect<const N: usize>(
    title: &str,
    arm: &impl Chain<N, Scalar = f64>,
    evaluator: Result<PoeChain<f64, N>, screwgen::ChainError>,
    values: &[f64],
) -> Result<(), String> {
    let evaluator = evaluator.map_err(|e| e.to_string())?;
    let theta: [f64; N] = if values.is_empty() {
        core::array::from_fn(|i| 0.3 - 0.17 * i as f64)
    } else {
        values
            .try_into()
            .map_err(|_| format!("{title} has {N} joints, found {} values", values.len()))?
    };
    println!("{title}, θ = {theta:?}\n");
    let all = arm.kinematics(&theta);
    println!("g_e(θ) ={:.6}", all.pose.to_homogeneous());
    println!("J^s(θ), rows [v; ω] ={:.6}", all.spatial_jacobian);
    println!("J^b(θ), rows [v; ω] ={:.6}", all.body_jacobian);

    let mapped = all.pose.adjoint() * all.body_jacobian;
    let residual = (mapped - all.spatial_jacobian).amax();
    println!("check: max |J^s − Ad_g J^b| = {residual:.2e}");
    let reference = evaluator.kinematics(&theta);
    let difference = (reference.spatial_jacobian - all.spatial_jacobian)
        .amax()
        .max((reference.body_jacobian - all.body_jacobian).amax())
        .max((reference.pose.to_homogeneous() - all.pose.to_homogeneous()).amax());
    println!("check: max |generated − run-time evaluator| = {difference:.2e}\n");

    let mut rng = Sampler::new(BENCH_SEED);
    let limits = arm.joint_limits();
    let batch: Vec<[f64; N]> = (0..BATCH).map(|_| rng.within(&limits)).collect();
    let generated = median_ns(&batch, |theta| black_box(arm.kinematics(black_box(theta))));
    let looped = median_ns(&batch, |theta| {
        black_box(evaluator.kinematics(black_box(theta)))
    });
    let floor = median_ns(&batch, |theta| {
        for &angle in black_box(theta) {
            black_box(angle.sin_cos());
        }
    });
    println!(
        "g_e + J^s + J^b per configuration, median of 15 runs over the benchmark's {BATCH} \
         configurations within the joint limits (not the θ above; a quick look, \
         `cargo bench` measures properly):"
    );
    println!(
        "  generated code      {generated:7.1} ns   ({:.2}× the floor)",
        generated / floor
    );
    println!(
        "  run-time evaluator  {looped:7.1} ns   ({:.2}× the floor)",
        looped / floor
    );
    println!("  {N} × sin_cos floor  {floor:7.1} ns");
    println!(
        "  generated is {:.1}× faster than the evaluator",
        looped / generated
    );
    if residual > 1e-9 || difference > 1e-9 {
        return Err("a check failed".into());
    }
    Ok(())
}

/// Median time per call over 15 runs through `batch` (after one warm-up run),
/// each run calling `f` on every configuration of the batch 20 times.
fn median_ns<const N: usize, T>(batch: &[[f64; N]], mut f: impl FnMut(&[f64; N]) -> T) -> f64 {
    const PASSES: usize = 20;
    let mut run = || {
        let start = Instant::now();
        for _ in 0..PASSES {
            for theta in batch {
                black_box(f(theta));
            }
        }
        start.elapsed().as_nanos() as f64 / (PASSES * batch.len()) as f64
    };
    run();
    let mut runs: Vec<f64> = (0..15).map(|_| run()).collect();
    runs.sort_by(f64::total_cmp);
    runs[runs.len() / 2]
}
