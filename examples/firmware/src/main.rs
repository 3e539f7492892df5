//! screwgen on an emulated Cortex-M4F: `f32` kinematics of the catalog's UR5
//! and Panda, the UR5's gravity torques and inverse dynamics, one `solve_ik`, and every closed-form (`analytic_ik`) UR5
//! solution of four targets, printed over semihosting for the host to
//! check against `f64` (`examples/firmware-check`), then a semihosting exit
//! with the status.
//!
//! `cargo run --release` in this directory runs it on QEMU (`.cargo/config.toml`).
#![no_std]
#![no_main]

use core::fmt::Write;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};
use screwgen::{solve_ik, Chain, IkOptions, PoseAndJacobians, Se3};
use screwgen_firmware::{
    panda_kinematics, ur5_analytic_ik, ur5_gravity_torques, ur5_inverse_dynamics, ur5_kinematics,
    Ur5, ANALYTIC_IK_CONFIGURATIONS, ANALYTIC_IK_OUT_OF_REACH, IK_START, IK_TARGET,
    PANDA_CONFIGURATIONS, UR5_ACCELERATIONS, UR5_CONFIGURATIONS, UR5_GRAVITIES, UR5_VELOCITIES,
};

/// A panic prints where, then exits with failure: CI sees a non-zero status.
#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    if let Ok(mut out) = hio::hstdout() {
        let _ = writeln!(out, "panic: {info}");
    }
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::bkpt();
    }
}

/// Writes `values` as space-separated shortest round-trip decimals.
fn numbers(out: &mut impl Write, values: impl IntoIterator<Item = f32>) -> core::fmt::Result {
    for value in values {
        write!(out, " {value}")?;
    }
    Ok(())
}

/// One line per configuration: `kinematics <arm> <N> θ | R (by rows) p | J^s | J^b`,
/// the Jacobians column by column (nalgebra's storage order).
fn report<const N: usize>(
    out: &mut impl Write,
    arm: &str,
    theta: &[f32; N],
    all: &PoseAndJacobians<f32, N>,
) -> core::fmt::Result {
    write!(out, "kinematics {arm} {N}")?;
    numbers(out, theta.iter().copied())?;
    write!(out, " |")?;
    numbers(out, pose_numbers(&all.pose))?;
    write!(out, " |")?;
    numbers(out, all.spatial_jacobian.iter().copied())?;
    write!(out, " |")?;
    numbers(out, all.body_jacobian.iter().copied())?;
    writeln!(out)
}

/// One line per UR5 state: `dynamics ur5 <N> θ | θ̇ | θ̈ | gravity | g(θ) | τ`,
/// g(θ) the gravity torques, τ the inverse dynamics.
fn report_dynamics(
    out: &mut impl Write,
    theta: &[f32; 6],
    theta_dot: &[f32; 6],
    theta_ddot: &[f32; 6],
    gravity: &[f32; 3],
) -> core::fmt::Result {
    let g = (*gravity).into();
    write!(out, "dynamics ur5 6")?;
    for values in [&theta[..], &theta_dot[..], &theta_ddot[..], &gravity[..]] {
        numbers(out, values.iter().copied())?;
        write!(out, " |")?;
    }
    numbers(out, ur5_gravity_torques(theta, &g).iter().copied())?;
    write!(out, " |")?;
    numbers(
        out,
        ur5_inverse_dynamics(theta, theta_dot, theta_ddot, &g)
            .iter()
            .copied(),
    )?;
    writeln!(out)
}

/// R by rows, then p.
fn pose_numbers(pose: &Se3<f32>) -> impl Iterator<Item = f32> + '_ {
    (0..9)
        .map(|k| pose.rotation[(k / 3, k % 3)])
        .chain(pose.translation.iter().copied())
}

/// Every closed-form solution of `target`: `analytic ur5 <k> <count> | g_e`
/// (R by rows, then p), then per solution, in the solver's order,
/// `solution ur5 <k> <exact> <shoulder> <elbow> <wrist> | θ`.
fn report_analytic(out: &mut impl Write, k: usize, target: &Se3<f32>) -> core::fmt::Result {
    let solutions = ur5_analytic_ik(target);
    write!(out, "analytic ur5 {k} {} |", solutions.len())?;
    numbers(out, pose_numbers(target))?;
    writeln!(out)?;
    for entry in solutions.entries() {
        let branch = entry.branch;
        write!(
            out,
            "solution ur5 {k} {} {} {} {} |",
            entry.exact, branch.shoulder, branch.elbow, branch.wrist
        )?;
        numbers(out, entry.theta)?;
        writeln!(out)?;
    }
    Ok(())
}

fn run(out: &mut impl Write) -> Result<bool, core::fmt::Error> {
    writeln!(out, "screwgen firmware example: f32 on a Cortex-M4F")?;
    for theta in &UR5_CONFIGURATIONS {
        report(out, "ur5", theta, &ur5_kinematics(theta))?;
    }
    for theta in &PANDA_CONFIGURATIONS {
        report(out, "panda", theta, &panda_kinematics(theta))?;
    }
    for k in 0..UR5_CONFIGURATIONS.len() {
        report_dynamics(
            out,
            &UR5_CONFIGURATIONS[k],
            &UR5_VELOCITIES[k],
            &UR5_ACCELERATIONS[k],
            &UR5_GRAVITIES[k],
        )?;
    }
    let target = Ur5.forward_kinematics(&IK_TARGET);
    let converged = match solve_ik(&Ur5, &target, &IK_START, &IkOptions::default()) {
        Ok(solution) => {
            write!(
                out,
                "ik ur5 6 {} {} |",
                solution.status.is_converged(),
                solution.iterations
            )?;
            numbers(out, IK_TARGET)?;
            write!(out, " |")?;
            numbers(out, solution.theta)?;
            writeln!(out)?;
            solution.status.is_converged()
        }
        Err(error) => {
            writeln!(out, "ik ur5 error: {error:?}")?;
            false
        }
    };
    for (k, theta) in ANALYTIC_IK_CONFIGURATIONS.iter().enumerate() {
        report_analytic(out, k, &Ur5.forward_kinematics(theta))?;
    }
    let mut far = Ur5.forward_kinematics(&ANALYTIC_IK_CONFIGURATIONS[0]);
    far.translation = ANALYTIC_IK_OUT_OF_REACH.into();
    report_analytic(out, ANALYTIC_IK_CONFIGURATIONS.len(), &far)?;
    writeln!(out, "done")?;
    Ok(converged)
}

#[entry]
fn main() -> ! {
    let ok = match hio::hstdout() {
        Ok(mut out) => run(&mut out).unwrap_or(false),
        Err(()) => false,
    };
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::bkpt();
    }
}
