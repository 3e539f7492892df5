//! Instructions per call on the emulated core, for docs/performance.md: run with
//! `qemu-system-arm ... -icount shift=0`, where QEMU advances its virtual
//! clock by exactly 1 ns per instruction executed, and SysTick counts that
//! clock. The ticks per instruction are calibrated on a block of
//! `CALIBRATION` `nop`s, so no clock frequency is assumed. These are
//! instruction counts, not cycles: QEMU does not model the Cortex-M4's
//! pipeline, flash wait states or the FPU's latencies.
#![no_std]
#![no_main]

use core::fmt::Write;
use core::hint::black_box;

use cortex_m::peripheral::{syst::SystClkSource, SYST};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};
use screwgen::{Chain, Real};
use screwgen_firmware::{
    panda_kinematics, ur5_analytic_ik, ur5_gravity_torques, ur5_inverse_dynamics, ur5_kinematics,
    Ur5, ANALYTIC_IK_CONFIGURATIONS, PANDA_CONFIGURATIONS, UR5_ACCELERATIONS, UR5_CONFIGURATIONS,
    UR5_GRAVITIES, UR5_VELOCITIES,
};

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::bkpt();
    }
}

/// Calls per measurement.
const CALLS: u32 = 100;
/// `nop`s in the calibration block.
const CALIBRATION: u32 = 40_000;
/// SysTick's reload value: it counts down from this, 24 bits.
const RELOAD: u32 = 0x00ff_ffff;

/// 4000 `nop`s (a call and a loop iteration around them add about 0.1 %).
#[inline(never)]
fn nops() {
    // SAFETY: only nops.
    unsafe { core::arch::asm!(".rept 4000", "nop", ".endr", options(nomem, nostack)) }
}

/// SysTick ticks taken by `f` (less than 2^24).
fn ticks(f: &mut dyn FnMut()) -> u32 {
    // The counter reads 0 after a clear until its next tick reloads it, so
    // the elapsed count is taken modulo 2^24.
    let start = SYST::get_current();
    f();
    start.wrapping_sub(SYST::get_current()) & RELOAD
}

/// Instructions per call of `f`, averaged over `CALLS` calls, less the empty
/// loop's.
fn per_call(instructions_per_tick: f32, mut f: impl FnMut()) -> f32 {
    let loop_of = |f: &mut dyn FnMut()| {
        ticks(&mut || {
            for _ in 0..CALLS {
                f();
            }
        })
    };
    let empty = loop_of(&mut || {});
    let full = loop_of(&mut f);
    (full - empty) as f32 * instructions_per_tick / CALLS as f32
}

#[entry]
fn main() -> ! {
    let mut core = cortex_m::Peripherals::take().unwrap();
    let syst = &mut core.SYST;
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(RELOAD);
    syst.clear_current();
    syst.enable_counter();
    let calibration = ticks(&mut || {
        for _ in 0..CALIBRATION / 4000 {
            nops();
        }
    });
    let instructions_per_tick = CALIBRATION as f32 / calibration as f32;
    let ur5 = per_call(instructions_per_tick, || {
        black_box(ur5_kinematics(&black_box(UR5_CONFIGURATIONS[1])));
    });
    let gravity = UR5_GRAVITIES[1].into();
    let ur5_gravity = per_call(instructions_per_tick, || {
        black_box(ur5_gravity_torques(
            &black_box(UR5_CONFIGURATIONS[1]),
            &black_box(gravity),
        ));
    });
    let ur5_inverse = per_call(instructions_per_tick, || {
        black_box(ur5_inverse_dynamics(
            &black_box(UR5_CONFIGURATIONS[1]),
            &black_box(UR5_VELOCITIES[1]),
            &black_box(UR5_ACCELERATIONS[1]),
            &black_box(gravity),
        ));
    });
    let panda = per_call(instructions_per_tick, || {
        black_box(panda_kinematics(&black_box(PANDA_CONFIGURATIONS[1])));
    });
    // A generic target (8 exact solutions), and the three of the example.
    let target = Ur5.forward_kinematics(&ANALYTIC_IK_CONFIGURATIONS[0]);
    let analytic = per_call(instructions_per_tick, || {
        black_box(ur5_analytic_ik(&black_box(target)));
    });
    let targets = ANALYTIC_IK_CONFIGURATIONS.map(|theta| Ur5.forward_kinematics(&theta));
    let analytic_three = per_call(instructions_per_tick, || {
        for target in &targets {
            black_box(ur5_analytic_ik(&black_box(*target)));
        }
    }) / targets.len() as f32;
    let sincos = per_call(instructions_per_tick, || {
        black_box(black_box(0.7f32).sin_cos_of());
    });
    let sqrt = per_call(instructions_per_tick, || {
        black_box(screwgen::nalgebra::ComplexField::sqrt(black_box(0.7f32)));
    });
    let atan2 = per_call(instructions_per_tick, || {
        black_box(black_box(0.7f32).atan2_of(black_box(-0.4f32)));
    });
    if let Ok(mut out) = hio::hstdout() {
        let _ = writeln!(
            out,
            "instructions per call (QEMU -icount shift=0; {instructions_per_tick} per SysTick tick):"
        );
        let _ = writeln!(out, "UR5 kinematics() {ur5:.0}");
        let _ = writeln!(out, "UR5 gravity_torques() {ur5_gravity:.0}");
        let _ = writeln!(out, "UR5 inverse_dynamics() {ur5_inverse:.0}");
        let _ = writeln!(out, "Panda kinematics() {panda:.0}");
        let _ = writeln!(out, "UR5 analytic_ik() {analytic:.0} (8 solutions)");
        let _ = writeln!(
            out,
            "UR5 analytic_ik() {analytic_three:.0} (mean of the example's three targets)"
        );
        let _ = writeln!(out, "sincosf {sincos:.0}");
        let _ = writeln!(out, "sqrtf {sqrt:.0}");
        let _ = writeln!(out, "atan2f {atan2:.0}");
    }
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::bkpt();
    }
}
