//! The link-time proof that the generated kinematics and dynamics and the
//! run-time `solve_ik` have no panic path.
//!
//! The panic handler calls `screwgen_kinematics_panic_path_survived`, a
//! function that exists nowhere. This image calls only the generated
//! `kinematics`, `forward_kinematics`, `spatial_jacobian` and `body_jacobian`
//! of the f32 UR5 and Panda, the UR5's closed-form `analytic_ik` and its
//! generated `gravity_torques` and `inverse_dynamics`, and `solve_ik` on the
//! UR5 with options of any method (and `sincosf`, `atan2f` and `sqrtf`
//! through them) on inputs the optimiser
//! cannot see (`black_box`), so if any panic (an index out of
//! bounds, an overflow check, an `unwrap`) survives optimisation in them, the
//! handler is reachable, the linker must resolve that symbol, and the build
//! fails with `undefined symbol: screwgen_kinematics_panic_path_survived`.
//!
//! What it proves: for this target and the release profile of this crate
//! (opt-level `s`, LTO), the optimised code of those functions contains no
//! call that can reach `panic`. It says nothing about other profiles, and
//! nothing about NaN or infinite results, which are not panics. The target of
//! `analytic_ik` is unseen, its `free` slice the literal `&[]`: a slice of the
//! wrong length is the interface's documented panic (`AnalyticIk`), outside
//! the proof.
//!
//! With `--features deliberate-panic` the image also indexes an array with an
//! index the optimiser cannot bound, and CI checks that this build fails to
//! link: the mechanism catches a real panic path.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use screwgen::nalgebra::Vector3;
use screwgen::{solve_ik, AnalyticIk, Chain, Dynamics, IkMethod, IkOptions};
use screwgen_firmware::{
    Panda, Ur5, IK_START, PANDA_CONFIGURATIONS, UR5_ACCELERATIONS, UR5_CONFIGURATIONS,
    UR5_GRAVITIES, UR5_VELOCITIES,
};

extern "C" {
    /// Defined nowhere: referencing it from a reachable place fails the link.
    fn screwgen_kinematics_panic_path_survived() -> !;
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // SAFETY: never runs; the image links only if this call is unreachable.
    unsafe { screwgen_kinematics_panic_path_survived() }
}

#[entry]
fn main() -> ! {
    loop {
        let theta = black_box(UR5_CONFIGURATIONS[1]);
        black_box(Ur5.kinematics(&theta));
        black_box(Ur5.forward_kinematics(&theta));
        black_box(Ur5.spatial_jacobian(&theta));
        black_box(Ur5.body_jacobian(&theta));
        let target = black_box(Ur5.forward_kinematics(&theta));
        // `free` as a literal: a slice of the wrong length is a documented
        // panic of the interface (`AnalyticIk::analytic_ik`), not of the kernel.
        black_box(Ur5.analytic_ik(&target, &[]));
        let gravity: Vector3<f32> = black_box(UR5_GRAVITIES[3]).into();
        black_box(Ur5.gravity_torques(&theta, &gravity));
        let theta_dot = black_box(UR5_VELOCITIES[1]);
        let theta_ddot = black_box(UR5_ACCELERATIONS[1]);
        black_box(Ur5.inverse_dynamics(&theta, &theta_dot, &theta_ddot, &gravity));
        // The iterative solver with every option unseen: each method, any
        // tolerance, limit and seed (invalid ones are an `Err`, not a panic).
        let options = black_box(IkOptions {
            method: black_box(IkMethod::LevenbergMarquardt),
            ..IkOptions::default()
        });
        black_box(solve_ik(&Ur5, &target, &black_box(IK_START), &options).ok());
        let theta = black_box(PANDA_CONFIGURATIONS[1]);
        black_box(Panda.kinematics(&theta));
        black_box(Panda.forward_kinematics(&theta));
        black_box(Panda.spatial_jacobian(&theta));
        black_box(Panda.body_jacobian(&theta));
        #[cfg(feature = "deliberate-panic")]
        {
            // A bounds check on an index only known at run time.
            black_box(theta[black_box(7usize)]);
        }
    }
}
