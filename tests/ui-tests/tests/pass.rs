//! The derive's output that must compile, and run: a good chain, tree and
//! f32 arm under `#![deny(warnings, clippy::all)]` (rustc's lints here,
//! clippy's in CI's clippy step, which checks every target), and a 200-joint
//! chain (issue 27: LLVM's debug-info writer overflowed rustc's stack on
//! the generated bodies' nested scopes). The workspace's Cargo.toml builds
//! this crate's tests at opt-level 0 with full debug info, as the dev
//! profile does, whatever CI sets for the other tests.
//!
//! These were trybuild `pass` cases; with any `pass` case trybuild runs
//! `cargo build` for its own dev-profile build of screwgen and every
//! dependency and for each of the ~85 `compile_fail` cases one at a time,
//! without one `cargo check` of them all together (tests/ui.rs).
// As trybuild did (`-A dead_code`): the derive's items a case does not use.
#![allow(dead_code)]

#[path = "../pass/deny_warnings.rs"]
mod deny_warnings;

#[path = "../pass/chain_of_200_joints.rs"]
mod chain_of_200_joints;

#[test]
fn generated_code_is_warning_free() {
    deny_warnings::run();
}

#[test]
fn chain_of_200_joints_builds_with_full_debug_info() {
    chain_of_200_joints::run();
}
