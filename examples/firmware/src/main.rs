//! screwgen on an emulated Cortex-M4F: `f32` kinematics of the catalog's UR5
//! and Panda and one `solve_ik`, printed over semihosting for the host to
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
    panda_kinematics, ur5_kinematics, Ur5, IK_START, IK_TARGET, PANDA_CONFIGURATIONS,
    UR5_CONFIGURATIONS,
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

/// R by rows, then p.
fn pose_numbers(pose: &Se3<f32>) -> impl Iterator<Item = f32> + '_ {
    (0..9)
        .map(|k| pose.rotation[(k / 3, k % 3)])
        .chain(pose.translation.iter().copied())
}

fn run(out: &mut impl Write) -> Result<bool, core::fmt::Error> {
    writeln!(out, "screwgen firmware example: f32 on a Cortex-M4F")?;
    for theta in &UR5_CONFIGURATIONS {
        report(out, "ur5", theta, &ur5_kinematics(theta))?;
    }
    for theta in &PANDA_CONFIGURATIONS {
        report(out, "panda", theta, &panda_kinematics(theta))?;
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
