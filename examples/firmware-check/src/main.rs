//! `screwgen-firmware-check < qemu-output.txt`: checks the firmware's output
//! against the f64 oracle (exit status 1 if it is off).
//! `screwgen-firmware-check measure`: the f32 error over 10⁴ random
//! configurations per arm, of the UR5's dynamics over 10⁴ states and of the
//! closed-form UR5 IK over 10⁴ targets, as
//! in docs/guide/firmware.md.

use std::io::Read;
use std::process::ExitCode;

use screwgen_firmware_check::{
    check_output, measure, measure_analytic, measure_dynamics, single, Panda, Ur5,
    ANALYTIC_ANGLE_SCALE, ANALYTIC_POSE_BOUND, JACOBIAN_BOUND, POSE_BOUND, TORQUE_BOUND,
};

/// Configurations per arm for `measure`.
const SAMPLES: usize = 10_000;

fn main() -> ExitCode {
    if std::env::args().nth(1).as_deref() == Some("measure") {
        let ur5 = measure(&single::Ur5, &Ur5, SAMPLES, 1);
        let panda = measure(&single::Panda, &Panda, SAMPLES, 2);
        println!("largest |f32 - f64| over {SAMPLES} random configurations within the limits:");
        println!(
            "UR5:   g_e {:.2e}, J^s and J^b {:.2e}",
            ur5.pose, ur5.jacobian
        );
        println!(
            "Panda: g_e {:.2e}, J^s and J^b {:.2e}",
            panda.pose, panda.jacobian
        );
        println!("bounds: g_e {POSE_BOUND:e}, Jacobians {JACOBIAN_BOUND:e}");
        let dynamics = measure_dynamics(SAMPLES, 3);
        println!(
            "UR5 dynamics over {SAMPLES} random states (|τ| up to {:.1} N·m): g(θ) {:.2e}, τ {:.2e} N·m; bound {TORQUE_BOUND:e}",
            dynamics.largest_torque, dynamics.deviation.gravity, dynamics.deviation.inverse
        );
        let analytic = measure_analytic(SAMPLES, 15);
        println!(
            "UR5 analytic_ik over {} targets ({} solutions; {} targets with unmatched sets):",
            analytic.targets, analytic.solutions, analytic.mismatched
        );
        println!(
            "  largest |θ_f32 - θ_f64| {:.2e} rad (times σ_min(J^s): {:.2e}), pose {:.2e} (rad and m; exact {:.2e}, least-squares {:.2e})",
            analytic.deviation.angle,
            analytic.deviation.scaled_angle,
            analytic.deviation.pose,
            analytic.pose_exact_and_least_squares.0,
            analytic.pose_exact_and_least_squares.1,
        );
        let worst: Vec<String> = analytic
            .worst_angles
            .iter()
            .map(|a| format!("{a:.1e}"))
            .collect();
        println!(
            "  the unmatched targets: each has an f64 solution with σ_min(J^s) <= {:.2e}",
            analytic.mismatched_smallest_singular_value
        );
        println!("  the ten worst angles: {}", worst.join(" "));
        println!(
            "bounds: angle times σ_min {ANALYTIC_ANGLE_SCALE:e}, pose {ANALYTIC_POSE_BOUND:e}"
        );
        return ExitCode::SUCCESS;
    }
    let mut output = String::new();
    if let Err(error) = std::io::stdin().read_to_string(&mut output) {
        eprintln!("firmware check: cannot read standard input: {error}");
        return ExitCode::FAILURE;
    }
    match check_output(&output) {
        Ok(report) => {
            println!(
                "firmware check: {} UR5 and {} Panda configurations within the bounds \
                 (largest |f32 - f64|: g_e {:.2e} <= {POSE_BOUND:e}, Jacobians {:.2e} <= {JACOBIAN_BOUND:e}); \
                 IK solution {:.2e} rad, {:.2e} m from its target in f64",
                report.configurations.0,
                report.configurations.1,
                report.deviation.pose,
                report.deviation.jacobian,
                report.ik_error.0,
                report.ik_error.1,
            );
            println!(
                "firmware check: {} analytic_ik targets, {} solutions matched to f64 by branch \
                 (largest |θ_f32 - θ_f64| {:.2e} rad, times σ_min {:.2e} <= {ANALYTIC_ANGLE_SCALE:e}; \
                 pose {:.2e} <= {ANALYTIC_POSE_BOUND:e})",
                report.analytic.0,
                report.analytic.1,
                report.analytic_deviation.angle,
                report.analytic_deviation.scaled_angle,
                report.analytic_deviation.pose,
            );
            println!(
                "firmware check: {} UR5 dynamics states within the bound (largest |f32 - f64|: \
                 g(θ) {:.2e}, τ {:.2e} <= {TORQUE_BOUND:e} N·m)",
                report.dynamics, report.torque_deviation.gravity, report.torque_deviation.inverse,
            );
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("firmware check failed: {error}");
            ExitCode::FAILURE
        }
    }
}
